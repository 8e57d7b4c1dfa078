#version 460
// 2D noise, 256^2 RGBA8: RG = curl of a tiling Perlin field (divergence-free distortion for the
// detail noise, "turbulence" [6.2.1]), B = streaky fBm for the cirrus layer [5.4], A unused.
#include "shared/gpu_params.h"
#include "shared/noise.glsl"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D texture2d;
layout(push_constant) uniform Push { NoiseBakeParams p; };

float potential(vec2 uv) { return perlin_fbm(vec3(uv * 4.0, 0.5), 4, 3, p.seed); }

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, uvec2(p.size)))) return;
  vec2 uv = (vec2(texel) + 0.5) / float(p.size);
  float e = 1.0 / float(p.size);
  // curl of a scalar potential: (dN/dy, -dN/dx), central differences; wraps with the period.
  float dx = (potential(uv + vec2(e, 0)) - potential(uv - vec2(e, 0))) / (2.0 * e);
  float dy = (potential(uv + vec2(0, e)) - potential(uv - vec2(0, e))) / (2.0 * e);
  vec2 curl = clamp(vec2(dy, -dx) / 8.0, -1.0, 1.0);
  // Cirrus: isotropic fBm here; the sky pass stretches it along the wind into streaks.
  float streaks = perlin_fbm(vec3(uv * 8.0, 0.75), 8, 4, p.seed + 9u);
  imageStore(texture2d, ivec2(texel), vec4(curl * 0.5 + 0.5, streaks, 1.0));
}
