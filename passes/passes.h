// What the passes share. Each pass lives in a header of its own, passes/<name>_pass.h: its
// add_*_pass function declares what the pass reads and writes (once: for a compute pass that list,
// in order, is also its shader's bindings 0, 1, 2, ...), names the shader and push-constant
// struct, and records its dispatch; the graph does the rest (pipelines, descriptors, barriers,
// layouts, memory, culling). Assembling passes needs no GPU.
#pragma once

#include "graph/render_graph.h"
#include "shared/gpu_params.h"

namespace nimbus {

// The cloud model's persistent textures (graph.create_persistent_image): made once per key and
// kept across frames and graphs.
struct CloudTextureHandles {
  ImageHandle base;      // 128^3 RGBA8 with mips: Perlin-Worley + Worley fBm
  ImageHandle detail;    // 32^3 RGBA8 with mips: Worley fBm
  ImageHandle noise2d;   // 256^2 RGBA8: curl (RG), cirrus (B)
  ImageHandle weather;   // coverage, precipitation, type
  ImageHandle profiles;  // the genus profile LUT (renderer/profile_lut.h): density, erosion
};

}  // namespace nimbus
