// The per-frame parameter upload (FrameParams, a uniform buffer).
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Computes a frame's parameters, given the previous frame's as they were uploaded (null on the
// first frame): reprojection needs last frame's camera as it was, not as recomputed.
using FrameParamsSource =
    std::function<gpu::FrameParams(uint64_t frame, const gpu::FrameParams* previous)>;

// Uploads this frame's FrameParams into a uniform buffer, which it returns.
inline BufferHandle add_frame_params_pass(RenderGraph& graph, FrameParamsSource params) {
  BufferHandle buffer = graph.create_buffer("frame params", {sizeof(gpu::FrameParams)});
  // The previous frame's parameters, as they were uploaded: reprojection reads its camera and
  // wind from them.
  auto previous = std::make_shared<std::optional<gpu::FrameParams>>();
  // vkCmdUpdateBuffer: the parameters travel in the command buffer, no staging memory needed.
  graph.add_pass("upload frame params").transfer_dst(buffer).execute([=](PassContext& ctx) {
    gpu::FrameParams p = params(
        ctx.frame(), ctx.frame() > 0 && previous->has_value() ? &previous->value() : nullptr);
    *previous = p;
    vkCmdUpdateBuffer(ctx.cmd(), ctx.buffer(buffer).buffer(), 0, sizeof p, &p);
  });
  return buffer;
}

}  // namespace nimbus
