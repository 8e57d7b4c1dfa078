#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_reprojection_pass(RenderGraph& graph, PipelineCache& pipelines,
                                  BufferHandle frame_params, const CloudTraceOutputs& trace,
                                  uint32_t width, uint32_t height) {
  ImageHandle history = graph.create_history_image(
      "clouds (reprojected)",
      {.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  const ComputePipeline& pipeline = pipelines.get(
      "reproject",
      {{BindingType::UniformBuffer, BindingType::SampledImage, BindingType::SampledImage,
        BindingType::SampledImage, BindingType::StorageImage},
       0});
  graph.add_pass("reprojection")
      .uniform_read(frame_params)
      .sampled_read(trace.clouds)
      .sampled_read(trace.depth)
      .history_read(history)
      .storage_write(history)
      .execute([=, &pipeline](PassContext& ctx) {
        ctx.dispatch(pipeline,
                     {Bind::uniform(frame_params), Bind::sampled(trace.clouds),
                      Bind::sampled(trace.depth), Bind::history(history), Bind::storage(history)},
                     PassContext::NoPush{}, PassContext::groups(width, NIMBUS_TILE),
                     PassContext::groups(height, NIMBUS_TILE));
      });
  return history;
}

}  // namespace nimbus
