// Tonemapping: exposure, Hable's filmic curve, sRGB encoding.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Exposure + Hable filmic + sRGB of `hdr` into a new RGBA8 image; `raw` skips the curve.
inline ImageHandle add_tonemap_pass(RenderGraph& graph, ImageHandle hdr, float exposure, bool raw) {
  const ImageDesc hdr_desc = graph.resource(hdr.index).image;
  ImageHandle ldr = graph.create_image(
      "ldr",
      {.width = hdr_desc.width, .height = hdr_desc.height, .format = VK_FORMAT_R8G8B8A8_UNORM});
  graph.add_pass("tonemap")
      .shader("tonemap")
      .push<gpu::TonemapParams>()
      .sampled_read(hdr)
      .storage_write(ldr)
      .execute([=](PassContext& ctx) {
        gpu::TonemapParams p{exposure, 11.2f, hdr_desc.width, hdr_desc.height, raw ? 1u : 0u, 0,
                             0,        0};
        ctx.dispatch(p, PassContext::groups(hdr_desc.width, NIMBUS_TILE),
                     PassContext::groups(hdr_desc.height, NIMBUS_TILE));
      });
  return ldr;
}

}  // namespace nimbus
