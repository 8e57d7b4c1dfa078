#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {
namespace {

constexpr uint32_t k_base_seed = 1, k_detail_seed = 2, k_noise2d_seed = 3;

void add_bake(RenderGraph& graph, PipelineCache& pipelines, const char* shader, ImageHandle image,
              uint32_t seed) {
  const ImageDesc desc = graph.resource(image.index).image;
  const ComputePipeline& pipeline =
      pipelines.get(shader, {{BindingType::StorageImage}, sizeof(gpu::NoiseBakeParams)});
  const uint32_t local = desc.is_3d() ? 4 : 8;
  graph.add_pass(std::string("bake ") + graph.resource(image.index).name)
      .storage_write(image)
      .run_once()
      .execute([=, &pipeline](PassContext& ctx) {
        gpu::NoiseBakeParams p{desc.width, seed};
        ctx.dispatch(pipeline, {Bind::storage_mip(image, 0)}, p,
                     PassContext::groups(desc.width, local),
                     PassContext::groups(desc.height, local),
                     desc.is_3d() ? PassContext::groups(desc.depth, local) : 1);
      });
}

// One pass per level: each reads level - 1 and writes level of the same image, so the graph puts
// a barrier between levels.
void add_mip_chain(RenderGraph& graph, PipelineCache& pipelines, ImageHandle image) {
  const ImageDesc desc = graph.resource(image.index).image;
  const ComputePipeline& pipeline = pipelines.get(
      "downsample_3d",
      {{BindingType::StorageImage, BindingType::StorageImage}, sizeof(gpu::DownsampleParams)});
  for (uint32_t level = 1; level < desc.mip_levels; ++level) {
    gpu::DownsampleParams p{std::max(desc.width >> level, 1u), std::max(desc.height >> level, 1u),
                            std::max(desc.depth >> level, 1u), level};
    graph.add_pass(graph.resource(image.index).name + " mip " + std::to_string(level))
        .storage_read_write(image)
        .run_once()
        .execute([=, &pipeline](PassContext& ctx) {
          ctx.dispatch(pipeline,
                       {Bind::storage_mip(image, level - 1), Bind::storage_mip(image, level)}, p,
                       PassContext::groups(p.size_x, 4), PassContext::groups(p.size_y, 4),
                       PassContext::groups(p.size_z, 4));
        });
  }
}

}  // namespace

void add_noise_bake_passes(RenderGraph& graph, PipelineCache& pipelines,
                           const CloudTextureHandles& textures) {
  add_bake(graph, pipelines, "bake_base_noise", textures.base, k_base_seed);
  add_mip_chain(graph, pipelines, textures.base);
  add_bake(graph, pipelines, "bake_detail_noise", textures.detail, k_detail_seed);
  add_mip_chain(graph, pipelines, textures.detail);
  add_bake(graph, pipelines, "bake_noise_2d", textures.noise2d, k_noise2d_seed);
}

}  // namespace nimbus
