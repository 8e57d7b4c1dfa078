// The cloud shadow map (cloud_shadow.comp bakes it, passes/cloud_shadow_pass.h): a top-down 2D
// texture around the camera holding the transmittance of sunlight through the whole cloud layer,
// for sun rays that leave the layer's bottom at each texel. A point below the layer takes the
// texel where its sun ray crosses the bottom; a point inside it the part of the layer above it.
// The layer is the band of the shell the trace marches (FrameParams.clouds.march_bottom_m and
// march_top_m: the heights a genus table can fill, else the shell), so its 16 steps fall in it.
// Needs `f` (FrameParams) in scope. Metres, the cloud model's frame (the ground's sphere about a
// centre under the world's origin).
#ifndef NIMBUS_CLOUD_SHADOW_GLSL
#define NIMBUS_CLOUD_SHADOW_GLSL
#include "shared/cloud_math.h"

// Half the map's width (m): it covers the aerial perspective's reach, at most 40 km (texels of
// 2 * 40 km / size; shadows are soft at that scale, and the layer's far side is faint in haze).
float cloud_shadow_half_extent() { return min(f.march.max_distance_m, 40000.0); }

// The sun's elevation as the map sees it: at least about 1 degree (a shadow then falls up to
// ~60x the layer's height from its cloud, mostly beyond the map, where nothing is shadowed).
float cloud_shadow_sun_y() { return max(f.sun.direction.y, 0.0175); }

// Length (m) of the bake's march along the sun through the layer: the whole layer, at most the
// map's width (the clouds the trace draws end at march.max_distance too).
float cloud_shadow_march_m() {
  return min((f.clouds.march_top_m - f.clouds.march_bottom_m) / cloud_shadow_sun_y(),
             2.0 * cloud_shadow_half_extent());
}

// The map's centre: the camera's position snapped to whole texels, so the baked texels do not
// crawl under a moving camera.
vec2 cloud_shadow_centre(float size) {
  float texel = 2.0 * cloud_shadow_half_extent() / size;
  return floor(f.camera.position.xz / texel + 0.5) * texel;
}

// World xz at the layer's bottom of texel coordinate uv in [0, 1].
vec2 cloud_shadow_xz(vec2 uv, float size) {
  return cloud_shadow_centre(size) + (uv * 2.0 - 1.0) * cloud_shadow_half_extent();
}

// Height above the curved ground of a world point (m).
float cloud_shadow_height(vec3 world) {
  return length(world + vec3(0.0, k_earth_radius_m, 0.0)) - k_earth_radius_m;
}

// Transmittance of sunlight through the clouds to the world point `world`, in [0, 1]: 1 above
// the layer, and with the sun below the horizon (the atmosphere's transmittance darkens it then).
float cloud_shadow(sampler2D map, vec3 world) {
  if (f.sun.direction.y <= 0.0) return 1.0;
  float height = cloud_shadow_height(world);
  float bottom = f.clouds.march_bottom_m, top = f.clouds.march_top_m;
  if (height >= top) return 1.0;
  vec3 sun = f.sun.direction;
  // Along the sun ray, back (or forward) to where it crosses the layer's bottom.
  vec2 xz = world.xz + sun.xz * ((bottom - height) / cloud_shadow_sun_y());
  float size = float(textureSize(map, 0).x);
  vec2 uv = (xz - cloud_shadow_centre(size)) / (2.0 * cloud_shadow_half_extent()) + 0.5;
  // Beyond the map nothing is known: unshadowed, faded in over its outer tenth so no edge shows.
  float edge = max(abs(uv.x - 0.5), abs(uv.y - 0.5)) * 2.0;
  float through = mix(textureLod(map, uv, 0.0).r, 1.0, smoothstep(0.9, 1.0, edge));
  // Inside the layer only the part above the point shades it (by length along the ray).
  return pow(through, saturate((top - height) / max(top - bottom, 1.0)));
}

#endif
