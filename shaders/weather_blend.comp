#version 460
// The weather map between two weather states A (being replaced) and B (arriving), at
// `progress` of the transition. Not a cross-fade: each texel turns from A to B at its own
// moment, `arrival`, within a short window, so the map at any moment is A in some places and B
// in others, with a moving edge between them (docs/cloud-model.md, "Weather over time").
//
// The edge grows B's cloud cells out of their cores: a texel's arrival is 1 - B's coverage, so
// B's densest cores turn first and the edge then follows B's own coverage contours outward as
// the threshold 1 - progress falls (clear sky of B, where A's cells linger, turns last). A front
// sweeping the map along the wind was the alternative; the map tiles, though, so one sweep across
// a tile shows every tile seam as a straight edge, while contours of the tiling map tile too.
// Precipitation and type switch with coverage: a texel is all A or, after its window, all B.
// Where B is mostly cloud, its last texels turn before the end (about 80 % of the transition for
// an overcast B): the order, not the pace, comes from B's coverage.
#include "shared/gpu_params.h"
#include "shared/noise.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D states;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D weather;
layout(push_constant) uniform Push { WeatherBlendParams p; };

// Weight of the fBm in a texel's arrival, [0, 1]: 0 grows every cell as an exact copy of its final
// outline; 0.5 roughens the growing edge into lobes while B's cores still lead; above ~0.6 the
// noise, not B's cells, decides the order and the transition looks like a dissolve.
const float k_roughness = 0.5;
// Half the part of the transition over which one texel changes, (0, 0.5]: 0.06 gives edges
// about 1 to 3 % of the map wide (about 1 km on a 60 km map); much wider and the edge turns into
// a local cross-fade.
const float k_edge = 0.06;

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, uvec2(p.size)))) return;
  vec4 a = texelFetch(states, ivec2(texel) + ivec2(0, p.from_row), 0);
  vec4 b = texelFetch(states, ivec2(texel) + ivec2(0, p.to_row), 0);
  vec2 uv = (vec2(texel) + 0.5) / float(p.size);
  int cells = int(p.cells);
  // fBm lies mostly in [0.3, 0.7]: stretched to [0, 1] so that the first and last texels turn
  // near the ends of the transition, and the map changes in every part of it.
  float fbm = perlin_fbm(vec3(uv * float(cells), 3.5), cells, 4, p.seed + 17u);
  float roughness = clamp((fbm - 0.5) * 2.5 + 0.5, 0.0, 1.0);
  float arrival = mix(1.0 - b.r, roughness, k_roughness);
  // progress 0 lies before every window and 1 after every one: A and B exactly at the ends.
  float front = mix(-k_edge, 1.0 + k_edge, p.progress);
  float turned = smoothstep(arrival - k_edge, arrival + k_edge, front);
  imageStore(weather, ivec2(texel), vec4(mix(a.rgb, b.rgb, turned), 1.0));
}
