// Reprojection: full-resolution clouds from the quarter-resolution trace and history.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/cloud_trace_pass.h"

namespace nimbus {

// Full-resolution clouds from the quarter-resolution trace and last frame's result, which it
// keeps as a history image and returns. `block` must be the trace's (f.temporal.trace_scale);
// `lightning`: the scene's lightning.enabled. Both are specialisation constants of the shader
// (reproject.comp says why), so the pipeline holds only the code the scene can reach.
inline ImageHandle add_reprojection_pass(RenderGraph& graph, BufferHandle frame_params,
                                         const CloudTraceOutputs& trace, uint32_t width,
                                         uint32_t height, uint32_t block = 2,
                                         bool lightning = false) {
  ImageHandle history = graph.create_history_image(
      "clouds (reprojected)",
      {.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  graph.add_pass("reprojection")
      .shader("reproject")
      .specialise(0, block)
      .specialise(1, lightning ? 1u : 0u)
      .uniform_read(frame_params)
      .sampled_read(trace.clouds)
      .sampled_read(trace.depth)
      .history_read(history)
      .storage_write(history)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(width, NIMBUS_TILE),
                     PassContext::groups(height, NIMBUS_TILE));
      });
  return history;
}

}  // namespace nimbus
