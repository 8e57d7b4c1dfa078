#version 460
// 3x3 tent filter (weights 1-2-1 per axis). Reads through a sampler, writes a storage image.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D destination;
layout(push_constant) uniform Push { BlurParams p; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(p.width) || pixel.y >= int(p.height)) return;
  vec4 sum = vec4(0.0);
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) {
      float w = float((2 - abs(x)) * (2 - abs(y)));
      ivec2 q = clamp(pixel + ivec2(x, y), ivec2(0), ivec2(p.width - 1, p.height - 1));
      sum += w * texelFetch(source, q, 0);
    }
  imageStore(destination, pixel, sum / 16.0);
}
