#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_god_rays_pass(RenderGraph& graph, PipelineCache& pipelines,
                              BufferHandle frame_params, ImageHandle clouds) {
  const ImageDesc full = graph.resource(clouds.index).image;
  const ImageDesc desc{.width = (full.width + 1) / 2,
                       .height = (full.height + 1) / 2,
                       .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  ImageHandle rays = graph.create_image("god rays", desc);
  const ComputePipeline& pipeline = pipelines.get(
      "god_rays",
      {{BindingType::UniformBuffer, BindingType::SampledImage, BindingType::StorageImage}, 0});
  graph.add_pass("god rays")
      .uniform_read(frame_params)
      .sampled_read(clouds)
      .storage_write(rays)
      .execute([=, &pipeline](PassContext& ctx) {
        ctx.dispatch(pipeline,
                     {Bind::uniform(frame_params), Bind::sampled(clouds), Bind::storage(rays)},
                     PassContext::NoPush{}, PassContext::groups(desc.width, NIMBUS_TILE),
                     PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return rays;
}

}  // namespace nimbus
