#version 460
// destination = value + offset, the offset a specialisation constant (PassBuilder::specialise)
#include "test_params.h"
layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(constant_id = 0) const uint k_offset = 0u;
layout(set = 0, binding = 0, rgba32f) uniform writeonly image2D destination;
layout(push_constant) uniform Push { TestParams p; };
void main() {
  ivec2 q = ivec2(gl_GlobalInvocationID.xy);
  if (q.x < int(p.width) && q.y < int(p.height))
    imageStore(destination, q, p.value + vec4(float(k_offset)));
}
