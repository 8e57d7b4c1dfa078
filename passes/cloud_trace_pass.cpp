#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

void add_clear_counters_pass(RenderGraph& graph, BufferHandle counters) {
  graph.add_pass("clear counters").transfer_dst(counters).execute([=](PassContext& ctx) {
    vkCmdFillBuffer(ctx.cmd(), ctx.buffer(counters).buffer(), 0, VK_WHOLE_SIZE, 0);
  });
}

CloudTraceOutputs add_cloud_trace_pass(RenderGraph& graph, PipelineCache& pipelines,
                                       BufferHandle frame_params,
                                       const CloudTextureHandles& textures, BufferHandle counters,
                                       uint32_t width, uint32_t height) {
  const ImageDesc desc{.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  CloudTraceOutputs out{graph.create_image("clouds", desc),
                        graph.create_image("cloud debug", desc)};
  const ComputePipeline& pipeline = pipelines.get(
      "clouds", {{BindingType::UniformBuffer, BindingType::SampledImage, BindingType::SampledImage,
                  BindingType::SampledImage, BindingType::SampledImage, BindingType::StorageImage,
                  BindingType::StorageImage, BindingType::StorageBuffer},
                 0});
  graph.add_pass("cloud trace")
      .uniform_read(frame_params)
      .sampled_read(textures.base)
      .sampled_read(textures.detail)
      .sampled_read(textures.noise2d)
      .sampled_read(textures.weather)
      .storage_write(out.clouds)
      .storage_write(out.debug)
      .storage_read_write(counters)
      .execute([=, &pipeline](PassContext& ctx) {
        ctx.dispatch(
            pipeline,
            {Bind::uniform(frame_params), Bind::sampled(textures.base, SamplerKind::LinearRepeat),
             Bind::sampled(textures.detail, SamplerKind::LinearRepeat),
             Bind::sampled(textures.noise2d, SamplerKind::LinearRepeat),
             Bind::sampled(textures.weather, SamplerKind::LinearRepeat), Bind::storage(out.clouds),
             Bind::storage(out.debug), Bind::storage(counters)},
            PassContext::NoPush{}, PassContext::groups(width, NIMBUS_TILE),
            PassContext::groups(height, NIMBUS_TILE));
      });
  return out;
}

}  // namespace nimbus
