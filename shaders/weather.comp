#version 460
// Weather map: R coverage, G precipitation, B cloud type (0 stratus, 0.5 stratocumulus,
// 1 cumulus), each from tiling noise plus a bias.   [5.3]
#include "shared/gpu_params.h"
#include "shared/noise.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D weather;
layout(push_constant) uniform Push { WeatherParams p; };

float remap01(float v, float lo, float hi) { return clamp((v - lo) / (hi - lo), 0.0, 1.0); }

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, uvec2(p.size)))) return;
  vec2 uv = (vec2(texel) + 0.5) / float(p.size);
  int cells = int(p.cells);
  // Coverage: Perlin fBm with Worley cells carved in, so clouds come in separate groups.
  float perlin = perlin_fbm(vec3(uv * float(cells), 0.5), cells, 4, p.seed);
  float cells_noise = worley_inverted(vec3(uv * float(cells * 2), 0.5), cells * 2, p.seed + 5u);
  // Remapped so that at bias 0 about a third of the sky holds cloud, in clumps.
  float coverage = clamp(remap01(mix(perlin, cells_noise, 0.45), 0.40, 0.72) + p.bias.x, 0.0, 1.0);
  float precipitation =
      clamp(perlin_fbm(vec3(uv * float(cells), 1.5), cells, 2, p.seed + 9u) - 0.5 + p.bias.y, 0.0, 1.0);
  float type = clamp(perlin_fbm(vec3(uv * float(max(cells / 2, 1)), 2.5), max(cells / 2, 1), 2,
                                p.seed + 13u) + p.bias.z, 0.0, 1.0);
  imageStore(weather, ivec2(texel) + ivec2(0, p.row), vec4(coverage, precipitation, type, 1.0));
}
