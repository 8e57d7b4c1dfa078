#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_accumulate_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle current,
                                bool running_mean) {
  const ImageDesc desc = graph.resource(current.index).image;
  ImageHandle history = graph.create_history_image("accumulated", desc);
  const ComputePipeline& pipeline = pipelines.get(
      "accumulate",
      {{BindingType::SampledImage, BindingType::StorageImage, BindingType::StorageImage},
       sizeof(gpu::AccumulateParams)});
  graph.add_pass("accumulate")
      .history_read(history)
      .storage_read(current)
      .storage_write(history)
      .execute([=, &pipeline](PassContext& ctx) {
        gpu::AccumulateParams p{running_mean ? 1.0f / static_cast<float>(ctx.frame() + 1) : 1.0f,
                                desc.width, desc.height};
        ctx.dispatch(pipeline,
                     {Bind::history(history), Bind::storage(current), Bind::storage(history)}, p,
                     PassContext::groups(desc.width, NIMBUS_TILE),
                     PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return history;
}

}  // namespace nimbus
