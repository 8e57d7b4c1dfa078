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
                                       uint32_t width, uint32_t height, bool quarter_resolution) {
  const uint32_t scale = quarter_resolution ? 2 : 1;
  const uint32_t w = (width + scale - 1) / scale, h = (height + scale - 1) / scale;
  const ImageDesc desc{.width = w, .height = h, .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  const std::string suffix = quarter_resolution ? " (quarter)" : "";
  CloudTraceOutputs out{
      graph.create_image("clouds" + suffix, desc),
      graph.create_image("cloud depth" + suffix,
                         {.width = w, .height = h, .format = VK_FORMAT_R32_SFLOAT}),
      graph.create_image("cloud debug" + suffix, desc)};
  const ComputePipeline& pipeline = pipelines.get(
      "clouds", {{BindingType::UniformBuffer, BindingType::SampledImage, BindingType::SampledImage,
                  BindingType::SampledImage, BindingType::SampledImage, BindingType::StorageImage,
                  BindingType::StorageImage, BindingType::StorageBuffer, BindingType::StorageImage},
                 0});
  graph.add_pass(quarter_resolution ? "cloud trace (quarter)" : "cloud trace")
      .uniform_read(frame_params)
      .sampled_read(textures.base)
      .sampled_read(textures.detail)
      .sampled_read(textures.noise2d)
      .sampled_read(textures.weather)
      .storage_write(out.clouds)
      .storage_write(out.debug)
      .storage_read_write(counters)
      .storage_write(out.depth)
      .execute([=, &pipeline](PassContext& ctx) {
        ctx.dispatch(
            pipeline,
            {Bind::uniform(frame_params), Bind::sampled(textures.base, SamplerKind::LinearRepeat),
             Bind::sampled(textures.detail, SamplerKind::LinearRepeat),
             Bind::sampled(textures.noise2d, SamplerKind::LinearRepeat),
             Bind::sampled(textures.weather, SamplerKind::LinearRepeat), Bind::storage(out.clouds),
             Bind::storage(out.debug), Bind::storage(counters), Bind::storage(out.depth)},
            PassContext::NoPush{}, PassContext::groups(w, NIMBUS_TILE),
            PassContext::groups(h, NIMBUS_TILE));
      });
  return out;
}

}  // namespace nimbus
