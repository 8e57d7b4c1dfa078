#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_accumulate_pass(RenderGraph& graph, ImageHandle current, bool running_mean) {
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
