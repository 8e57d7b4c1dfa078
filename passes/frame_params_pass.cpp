#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

BufferHandle add_frame_params_pass(RenderGraph& graph,
                                   std::function<gpu::FrameParams(uint64_t frame)> params) {
  BufferHandle buffer = graph.create_buffer("frame params", {sizeof(gpu::FrameParams)});
  // vkCmdUpdateBuffer: the parameters travel in the command buffer, no staging memory needed.
  graph.add_pass("upload frame params").transfer_dst(buffer).execute([=](PassContext& ctx) {
    gpu::FrameParams p = params(ctx.frame());
    vkCmdUpdateBuffer(ctx.cmd(), ctx.buffer(buffer).buffer(), 0, sizeof p, &p);
  });
  return buffer;
}

}  // namespace nimbus
