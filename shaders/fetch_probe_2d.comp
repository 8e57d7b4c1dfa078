#version 460
// Fetch-rate probe, 2D (nimbus bench): p.fetches bilinear textureLod fetches per invocation from
// a 2D texture (the curl map: its size, format and sampler, as the weather map and the curl are
// read once per march step) along coherent walks (fetch_probe.comp's, in the plane), summed and
// stored so that the compiler can drop none. Its rate prices the cloud pass's 2D fetches.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D plane;
layout(set = 0, binding = 1) writeonly buffer Sums { float sums[]; };
layout(push_constant) uniform Push { FetchProbeParams p; };

void main() {
  uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= p.width || id.y >= p.height) return;
  vec2 uv = vec2(id) * p.spacing;
  vec4 sum = vec4(0.0);
  for (uint i = 0u; i < p.fetches; ++i) {
    sum += textureLod(plane, uv, p.lod);
    uv += p.step.xy;
  }
  sums[id.y * p.width + id.x] = sum.x + sum.y + sum.z + sum.w;
}
