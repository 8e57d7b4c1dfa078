#version 460
// Transmittance LUT: transmittance from (radius, view cosine) to space, for every ray that does
// not hit the ground (Bruneton's mapping, shared/atmosphere.h). Depends on the atmosphere only:
// baked once per sky.* key set.   [Hillaire 2020, section 4]
#include "shared/atmosphere.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0, rgba32f) uniform writeonly image2D transmittance_out;
layout(push_constant) uniform Push { AtmosphereParams a; };

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(transmittance_out);
  if (texel.x >= size.x || texel.y >= size.y) return;
  vec2 unit = vec2(texel) / vec2(size - 1);
  vec2 r_mu = transmittance_lut_r_mu(a, unit);
  vec3 depth = optical_depth_to_top(a, r_mu.x, r_mu.y, 64);
  imageStore(transmittance_out, texel, vec4(exp(-depth), 1.0));
}
