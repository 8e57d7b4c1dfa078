#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_sky_pass(RenderGraph& graph, PipelineCache& pipelines, BufferHandle frame_params,
                         const CloudTextureHandles& textures, uint32_t width, uint32_t height) {
  ImageHandle sky = graph.create_image(
      "sky", {.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  const ComputePipeline& pipeline = pipelines.get(
      "sky",
      {{BindingType::UniformBuffer, BindingType::SampledImage, BindingType::StorageImage}, 0});
  graph.add_pass("sky")
      .uniform_read(frame_params)
      .sampled_read(textures.noise2d)
      .storage_write(sky)
      .execute([=, &pipeline](PassContext& ctx) {
        ctx.dispatch(
            pipeline,
            {Bind::uniform(frame_params),
             Bind::sampled(textures.noise2d, SamplerKind::LinearRepeat), Bind::storage(sky)},
            PassContext::NoPush{}, PassContext::groups(width, NIMBUS_TILE),
            PassContext::groups(height, NIMBUS_TILE));
      });
  return sky;
}

}  // namespace nimbus
