// Accumulation: the running mean of a static camera's frames (no temporal pipeline).
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Running mean over frames of `current` into a history image, which it returns; with
// `running_mean` false (a moving camera) each frame replaces the last.
inline ImageHandle add_accumulate_pass(RenderGraph& graph, ImageHandle current, bool running_mean) {
  const ImageDesc desc = graph.resource(current.index).image;
  ImageHandle history = graph.create_history_image("accumulated", desc);
  graph.add_pass("accumulate")
      .shader("accumulate")
      .push<gpu::AccumulateParams>()
      .history_read(history)
      .storage_read(current)
      .storage_write(history)
      .execute([=](PassContext& ctx) {
        gpu::AccumulateParams p{running_mean ? 1.0f / static_cast<float>(ctx.frame() + 1) : 1.0f,
                                desc.width, desc.height};
        ctx.dispatch(p, PassContext::groups(desc.width, NIMBUS_TILE),
                     PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return history;
}

}  // namespace nimbus
