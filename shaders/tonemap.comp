#version 460
// Exposure, Hable filmic curve and sRGB encoding into an 8-bit image (PNG output, display).
#include "shared/color.glsl"
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D ldr;
layout(push_constant) uniform Push { TonemapParams p; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(p.width) || pixel.y >= int(p.height)) return;
  vec3 color = texelFetch(hdr, pixel, 0).rgb;
  if (p.raw == 0u) color = hable_tonemap(color * p.exposure, p.white_point);
  imageStore(ldr, pixel, vec4(linear_to_srgb(color), 1.0));
}
