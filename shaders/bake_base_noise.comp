#version 460
// Base shape volume, 128^3 RGBA8, one noise period: R = Perlin-Worley (Perlin fBm dilated by
// inverted Worley fBm), G/B/A = inverted Worley fBm at 4, 8 and 16 cells.   [4.5, 6.1]
#include "shared/gpu_params.h"
#include "shared/noise.glsl"

layout(local_size_x = NIMBUS_VOLUME_GROUP_X, local_size_y = NIMBUS_VOLUME_GROUP_Y,
       local_size_z = NIMBUS_VOLUME_GROUP_Z) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image3D volume;
layout(push_constant) uniform Push { NoiseBakeParams p; };

void main() {
  uvec3 texel = gl_GlobalInvocationID;
  if (any(greaterThanEqual(texel, uvec3(p.size)))) return;
  vec3 uvw = (vec3(texel) + 0.5) / float(p.size);  // [0, 1) = one period
  // fBm flattens Perlin noise toward 0.5; stretch it back to use the full range.
  float perlin = clamp((perlin_fbm(uvw * 4.0, 4, 4, p.seed) - 0.5) * 2.2 + 0.5, 0.0, 1.0);
  float worley_low = worley_fbm(uvw * 4.0, 4, p.seed + 101u);
  // Dilate: remap(perlin, 0, 1, worley, 1), so Worley's cells give the billows.
  float perlin_worley = mix(worley_low, 1.0, perlin);
  vec4 value = vec4(perlin_worley, worley_low, worley_fbm(uvw * 8.0, 8, p.seed + 202u),
                    worley_fbm(uvw * 16.0, 16, p.seed + 303u));
  imageStore(volume, ivec3(texel), value);
}
