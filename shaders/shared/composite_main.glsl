// Composite: full-resolution clouds (premultiplied) over the sky, less the sunlit air the cloud
// shadows take away (god rays, volumetric), in linear HDR.
// In a debug view, the view's picture instead, in [0, 1] (the tonemap pass then only
// sRGB-encodes it).   [3.2.2, 6.2.3]
//
// The body composite.comp (the picture) and composite_debug.comp (NIMBUS_COMPOSITE_DEBUG: the
// debug views) include. The picture's variant has no debug views: lavapipe (Mesa 22.3) executes
// every case of a switch, so the picture paid for the views' 3D-noise and weather fetches.
// passes/composite_pass.h picks the variant by the graph's debug view.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D sky;
layout(set = 0, binding = 1) uniform sampler2D clouds;
layout(set = 0, binding = 2) uniform sampler2D god_rays;  // 1/8 x 1/2 resolution, shadowed air
layout(set = 0, binding = 3, rgba16f) uniform writeonly image2D hdr;
#ifdef NIMBUS_COMPOSITE_DEBUG
// The debug views' inputs, last: only this variant has them.
layout(set = 0, binding = 4) uniform sampler2D cloud_debug;  // trace resolution
layout(set = 0, binding = 5) uniform sampler3D base_noise;
layout(set = 0, binding = 6) uniform sampler3D detail_noise;
layout(set = 0, binding = 7) uniform sampler2D weather_map;
#endif
layout(push_constant) uniform Push { CompositeParams p; };

// The picture: sky, ground and god rays are exposed already (shared/sky.glsl, exposed_sunlight).
// The shadowed air is taken from the sky the clouds leave visible (the clouds' own air is
// shadowed in the aerial perspective). At most 3/4 of each channel: on grazing rays near the
// horizon the god rays' coarse march and the sky-view LUT's texels disagree, and an uncapped
// difference left only the blue there.
vec3 picture(ivec2 pixel, vec2 uv) {
  vec4 cloud = texelFetch(clouds, pixel, 0);
  vec3 background = texelFetch(sky, pixel, 0).rgb;
  background -= min(textureLod(god_rays, uv, 0.0).rgb, 0.75 * background);
  return background * (1.0 - cloud.a) + cloud.rgb;
}

#ifdef NIMBUS_COMPOSITE_DEBUG
// Cold-to-hot colour ramp for the step-count heat map.
vec3 heat(float x) {
  x = clamp(x, 0.0, 1.0);
  return clamp(vec3(1.5 * x - 0.25, 1.5 - abs(2.0 * x - 1.0) * 1.5, 1.0 - 2.0 * x) * 1.2, 0.0, 1.0);
}

// A debug view's picture, in [0, 1], or the picture itself for NIMBUS_VIEW_NONE.
vec3 debug_view(ivec2 pixel, vec2 uv) {
  vec4 debug = textureLod(cloud_debug, uv, 0.0);
  // Noise slices: the middle slice, one channel per quadrant (R G / B A) for the base volume.
  vec2 quadrant = floor(uv * 2.0);
  vec2 local = fract(uv * 2.0) * vec2(float(p.width) / float(p.height), 1.0);
  switch (p.debug_view) {
    case NIMBUS_VIEW_BASE_NOISE: {
      vec4 n = textureLod(base_noise, vec3(local, 0.5), 0.0);
      int channel = int(quadrant.x + 2.0 * quadrant.y);
      return vec3(n[channel]);
    }
    case NIMBUS_VIEW_DETAIL_NOISE:
      return textureLod(detail_noise, vec3(uv * vec2(float(p.width) / float(p.height), 1.0), 0.5), 0.0).rgb;
    case NIMBUS_VIEW_WEATHER:
      return textureLod(weather_map, uv * vec2(float(p.width) / float(p.height), 1.0), 0.0).rgb;
    case NIMBUS_VIEW_DENSITY: return vec3(1.0 - exp(-debug.r * 2.0));
    case NIMBUS_VIEW_TRANSMITTANCE: return vec3(debug.g);
    case NIMBUS_VIEW_STEPS: return heat(debug.b / 256.0);
    case NIMBUS_VIEW_LIGHT_DENSITY: return vec3(1.0 - exp(-debug.a * 0.5));
    default: return picture(pixel, uv);
  }
}
#endif

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(p.width) || pixel.y >= int(p.height)) return;
  vec2 uv = (vec2(pixel) + 0.5) / vec2(p.width, p.height);
#ifdef NIMBUS_COMPOSITE_DEBUG
  vec3 color = debug_view(pixel, uv);
#else
  vec3 color = picture(pixel, uv);
#endif
  imageStore(hdr, pixel, vec4(color, 1.0));
}
