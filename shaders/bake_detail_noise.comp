#version 460
// Detail (erosion) volume, 32^3 RGBA8 (A unused: 3-channel formats are not storage formats),
// inverted Worley fBm at 2, 4 and 8 cells.   [4.5, 6.1]
#include "shared/gpu_params.h"
#include "shared/noise.glsl"

layout(local_size_x = NIMBUS_VOLUME_GROUP_X, local_size_y = NIMBUS_VOLUME_GROUP_Y,
       local_size_z = NIMBUS_VOLUME_GROUP_Z) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image3D volume;
layout(push_constant) uniform Push { NoiseBakeParams p; };

void main() {
  uvec3 texel = gl_GlobalInvocationID;
  if (any(greaterThanEqual(texel, uvec3(p.size)))) return;
  vec3 uvw = (vec3(texel) + 0.5) / float(p.size);
  imageStore(volume, ivec3(texel),
             vec4(worley_fbm(uvw * 2.0, 2, p.seed), worley_fbm(uvw * 4.0, 4, p.seed + 11u),
                  worley_fbm(uvw * 8.0, 8, p.seed + 23u), 1.0));
}
