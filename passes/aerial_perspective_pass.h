// The aerial-perspective froxels (atmosphere_aerial.comp): the air's light and transmittance in
// front of each distance over the camera's frustum, per frame, in the clouds' shadow (the
// cloud shadow map); the cloud trace fades with it.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"

namespace nimbus {

// 32^3 froxels: 32 x 32 across the screen, 32 slices to march.max_distance.
inline constexpr uint32_t k_aerial_size = 32;

inline ImageHandle add_aerial_perspective_pass(RenderGraph& graph, BufferHandle frame_params,
                                               const AtmosphereLuts& luts,
                                               ImageHandle cloud_shadow_map) {
  ImageHandle aerial =
      graph.create_image("aerial perspective", {.width = k_aerial_size,
                                                .height = k_aerial_size,
                                                .depth = k_aerial_size,
                                                .format = VK_FORMAT_R32G32B32A32_SFLOAT});
  graph.add_pass("aerial perspective")
      .shader("atmosphere_aerial")
      .uniform_read(frame_params)
      .sampled_read(luts.transmittance)
      .sampled_read(luts.multiscatter)
      .storage_write(aerial)
      .sampled_read(cloud_shadow_map)  // cloud_shadow_pass.h: the clouds shade the air
      .execute([=](PassContext& ctx) {
        // One invocation per froxel column: it walks the slices front to back.
        ctx.dispatch(PassContext::groups(k_aerial_size, NIMBUS_TILE),
                     PassContext::groups(k_aerial_size, NIMBUS_TILE));
      });
  return aerial;
}

}  // namespace nimbus
