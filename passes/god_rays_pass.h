// God rays: crepuscular rays as a half-resolution radial blur toward the sun.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Crepuscular rays from the full-resolution clouds, at half resolution.
inline ImageHandle add_god_rays_pass(RenderGraph& graph, BufferHandle frame_params,
                                     ImageHandle clouds) {
  const ImageDesc full = graph.resource(clouds.index).image;
  const ImageDesc desc{.width = (full.width + 1) / 2,
                       .height = (full.height + 1) / 2,
                       .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  ImageHandle rays = graph.create_image("god rays", desc);
  graph.add_pass("god rays")
      .shader("god_rays")
      .uniform_read(frame_params)
      .sampled_read(clouds)
      .storage_write(rays)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(desc.width, NIMBUS_TILE),
                     PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return rays;
}

}  // namespace nimbus
