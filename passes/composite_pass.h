// Composite: clouds over the sky less the shadowed air (god rays), or a debug view.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Full-resolution clouds over the sky less the shadowed air, or a debug view, into a new HDR image.
// The picture and the debug views are two compiled variants (shaders/shared/composite_main.glsl).
inline ImageHandle add_composite_pass(RenderGraph& graph, ImageHandle sky, ImageHandle clouds,
                                      ImageHandle god_rays, ImageHandle cloud_debug,
                                      const CloudTextureHandles& textures, uint32_t debug_view) {
  const ImageDesc desc = graph.resource(sky.index).image;
  ImageHandle hdr = graph.create_image("composite", desc);
  const bool debug = debug_view != NIMBUS_VIEW_NONE;
  PassBuilder pass = graph.add_pass("composite");
  pass.shader(debug ? "composite_debug" : "composite")
      .push<gpu::CompositeParams>()
      .sampled_read(sky)
      .sampled_read(clouds)
      .sampled_read(god_rays)
      .storage_write(hdr);
  // Bindings follow the declarations: the debug views' inputs last, where only their variant
  // has them.
  if (debug)
    pass.sampled_read(cloud_debug)
        .sampled_read(textures.base, SamplerKind::LinearRepeat)
        .sampled_read(textures.detail, SamplerKind::LinearRepeat)
        .sampled_read(textures.weather, SamplerKind::LinearRepeat);
  pass.execute([=](PassContext& ctx) {
    gpu::CompositeParams p{desc.width, desc.height, debug_view, 0};
    ctx.dispatch(p, PassContext::groups(desc.width, NIMBUS_TILE),
                 PassContext::groups(desc.height, NIMBUS_TILE));
  });
  return hdr;
}

}  // namespace nimbus
