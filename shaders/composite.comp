#version 460
// Composite: full-resolution clouds (premultiplied) over the sky, less the sunlit air the cloud
// shadows take away (god rays, volumetric), in linear HDR.
// In a debug view, the view's picture instead, in [0, 1] (the tonemap pass then only
// sRGB-encodes it).   [3.2.2, 6.2.3]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D sky;
layout(set = 0, binding = 1) uniform sampler2D clouds;
layout(set = 0, binding = 2) uniform sampler2D god_rays;     // half resolution, shadowed air
layout(set = 0, binding = 3) uniform sampler2D cloud_debug;  // trace resolution
layout(set = 0, binding = 4) uniform sampler3D base_noise;
layout(set = 0, binding = 5) uniform sampler3D detail_noise;
layout(set = 0, binding = 6) uniform sampler2D weather_map;
layout(set = 0, binding = 7, rgba16f) uniform writeonly image2D hdr;
layout(push_constant) uniform Push { CompositeParams p; };

// Cold-to-hot colour ramp for the step-count heat map.
vec3 heat(float x) {
  x = clamp(x, 0.0, 1.0);
  return clamp(vec3(1.5 * x - 0.25, 1.5 - abs(2.0 * x - 1.0) * 1.5, 1.0 - 2.0 * x) * 1.2, 0.0, 1.0);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(p.width) || pixel.y >= int(p.height)) return;
  vec2 uv = (vec2(pixel) + 0.5) / vec2(p.width, p.height);
  vec4 cloud = texelFetch(clouds, pixel, 0);
  vec4 debug = textureLod(cloud_debug, uv, 0.0);
  vec3 color;
  // Noise slices: the middle slice, one channel per quadrant (R G / B A) for the base volume.
  vec2 quadrant = floor(uv * 2.0);
  vec2 local = fract(uv * 2.0) * vec2(float(p.width) / float(p.height), 1.0);
  switch (p.debug_view) {
    case NIMBUS_VIEW_BASE_NOISE: {
      vec4 n = textureLod(base_noise, vec3(local, 0.5), 0.0);
      int channel = int(quadrant.x + 2.0 * quadrant.y);
      color = vec3(n[channel]);
      break;
    }
    case NIMBUS_VIEW_DETAIL_NOISE:
      color = textureLod(detail_noise, vec3(uv * vec2(float(p.width) / float(p.height), 1.0), 0.5), 0.0).rgb;
      break;
    case NIMBUS_VIEW_WEATHER:
      color = textureLod(weather_map, uv * vec2(float(p.width) / float(p.height), 1.0), 0.0).rgb;
      break;
    case NIMBUS_VIEW_DENSITY: color = vec3(1.0 - exp(-debug.r * 2.0)); break;
    case NIMBUS_VIEW_TRANSMITTANCE: color = vec3(debug.g); break;
    case NIMBUS_VIEW_STEPS: color = heat(debug.b / 256.0); break;
    case NIMBUS_VIEW_LIGHT_DENSITY: color = vec3(1.0 - exp(-debug.a * 0.5)); break;
    default:
      // Sky, ground and god rays are exposed already (shared/sky.glsl, exposed_sunlight). The
      // shadowed air is taken from the sky the clouds leave visible (the clouds' own air is
      // shadowed in the aerial perspective). At most 3/4 of each channel: on grazing rays near
      // the horizon the half-resolution march and the sky-view LUT's texels disagree, and an
      // uncapped difference left only the blue there.
      vec3 background = texelFetch(sky, pixel, 0).rgb;
      background -= min(textureLod(god_rays, uv, 0.0).rgb, 0.75 * background);
      color = background * (1.0 - cloud.a) + cloud.rgb;
      break;
  }
  imageStore(hdr, pixel, vec4(color, 1.0));
}
