#include "graph/gpu_graph.h"
#include "passes/passes.h"

#include <memory>
#include <optional>

namespace nimbus {

BufferHandle add_frame_params_pass(RenderGraph& graph, FrameParamsSource params) {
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
