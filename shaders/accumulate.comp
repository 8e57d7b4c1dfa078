#version 460
// Temporal accumulation: history = mix(previous history, current, weight). With weight
// 1 / (frame + 1) the history is the mean of all frames so far.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D previous;
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D current;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D history;
layout(push_constant) uniform Push { AccumulateParams p; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(p.width) || pixel.y >= int(p.height)) return;
  vec4 value = mix(texelFetch(previous, pixel, 0), imageLoad(current, pixel), p.weight);
  imageStore(history, pixel, value);
}
