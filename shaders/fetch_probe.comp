#version 460
// Fetch-rate probe (nimbus bench): p.fetches trilinear textureLod fetches per invocation from a
// 3D volume (the base noise: its size, format and sampler) at mip p.lod, summed and stored so
// that the compiler can drop none. Coherent: each invocation walks a straight line, neighbouring
// invocations side by side, as the cloud march's rays read the volume; random: every fetch at a
// hashed position, so the texture cache rarely helps. Timed by the GPU timer like any pass.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler3D volume;
layout(set = 0, binding = 1) writeonly buffer Sums { float sums[]; };
layout(push_constant) uniform Push { FetchProbeParams p; };

// PCG hash (Jarzynski and Olano 2020): a well-mixed 32-bit value per call.
uint pcg(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

void main() {
  uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= p.width || id.y >= p.height) return;
  uint index = id.y * p.width + id.x;
  vec4 sum = vec4(0.0);
  if (p.random == 0u) {
    vec3 uvw = vec3(vec2(id) * p.spacing, 0.37);
    for (uint i = 0u; i < p.fetches; ++i) {
      sum += textureLod(volume, uvw, p.lod);
      uvw += p.step.xyz;
    }
  } else {
    uint h = pcg(index);
    for (uint i = 0u; i < p.fetches; ++i) {
      h = pcg(h);
      // 11 + 11 + 10 bits of the hash: a position on a 2048 x 2048 x 1024 grid over the tile.
      uvec3 cell = uvec3(h, h >> 11u, h >> 22u) & uvec3(2047u, 2047u, 1023u);
      sum += textureLod(volume, vec3(cell) * vec3(1.0 / 2048.0, 1.0 / 2048.0, 1.0 / 1024.0),
                        p.lod);
    }
  }
  sums[index] = sum.x + sum.y + sum.z + sum.w;
}
