#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_composite_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle sky,
                               ImageHandle clouds, ImageHandle god_rays, ImageHandle cloud_debug,
                               const CloudTextureHandles& textures, uint32_t debug_view,
                               glm::vec3 god_ray_color) {
  const ImageDesc desc = graph.resource(sky.index).image;
  ImageHandle hdr = graph.create_image("composite", desc);
  const ComputePipeline& pipeline = pipelines.get(
      "composite",
      {{BindingType::SampledImage, BindingType::SampledImage, BindingType::SampledImage,
        BindingType::SampledImage, BindingType::SampledImage, BindingType::SampledImage,
        BindingType::SampledImage, BindingType::StorageImage},
       sizeof(gpu::CompositeParams)});
  graph.add_pass("composite")
      .sampled_read(sky)
      .sampled_read(clouds)
      .sampled_read(god_rays)
      .sampled_read(cloud_debug)
      .sampled_read(textures.base)
      .sampled_read(textures.detail)
      .sampled_read(textures.weather)
      .storage_write(hdr)
      .execute([=, &pipeline](PassContext& ctx) {
        gpu::CompositeParams p{glm::vec4(god_ray_color, 0), desc.width, desc.height, debug_view, 0};
        ctx.dispatch(
            pipeline,
            {Bind::sampled(sky), Bind::sampled(clouds), Bind::sampled(god_rays),
             Bind::sampled(cloud_debug), Bind::sampled(textures.base, SamplerKind::LinearRepeat),
             Bind::sampled(textures.detail, SamplerKind::LinearRepeat),
             Bind::sampled(textures.weather, SamplerKind::LinearRepeat), Bind::storage(hdr)},
            p, PassContext::groups(desc.width, NIMBUS_TILE),
            PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return hdr;
}

}  // namespace nimbus
