#version 460
// One mip level of a 3D RGBA8 volume as the mean of the 2x2x2 texels below it. The light cone
// samples coarser levels as it goes.   [6.6]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_VOLUME_GROUP_X, local_size_y = NIMBUS_VOLUME_GROUP_Y,
       local_size_z = NIMBUS_VOLUME_GROUP_Z) in;
layout(set = 0, binding = 0, rgba8) uniform readonly image3D source;       // level - 1
layout(set = 0, binding = 1, rgba8) uniform writeonly image3D destination;  // level
layout(push_constant) uniform Push { DownsampleParams p; };

void main() {
  ivec3 texel = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(texel, ivec3(p.size_x, p.size_y, p.size_z)))) return;
  vec4 sum = vec4(0.0);
  for (int i = 0; i < 8; ++i) sum += imageLoad(source, texel * 2 + ivec3(i & 1, (i >> 1) & 1, i >> 2));
  imageStore(destination, texel, sum / 8.0);
}
