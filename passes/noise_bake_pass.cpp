#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {
namespace {

constexpr uint32_t k_base_seed = 1, k_detail_seed = 2, k_noise2d_seed = 3;

void add_bake(RenderGraph& graph, const char* shader, ImageHandle image, uint32_t seed) {
  const ImageDesc desc = graph.resource(image.index).image;
  const uint32_t local = desc.is_3d() ? 4 : 8;
  graph.add_pass(std::string("bake ") + graph.resource(image.index).name)
      .shader(shader)
      .push<gpu::NoiseBakeParams>()
      .storage_write(image, Mip{0})
      .run_once()
      .execute([=](PassContext& ctx) {
        gpu::NoiseBakeParams p{desc.width, seed};
        ctx.dispatch(p, PassContext::groups(desc.width, local),
                     PassContext::groups(desc.height, local),
                     desc.is_3d() ? PassContext::groups(desc.depth, local) : 1);
      });
}

// One pass per level: each reads level - 1 and writes level of the same image (two declarations
// of one resource, bindings 0 and 1), so the graph puts a barrier between levels.
void add_mip_chain(RenderGraph& graph, ImageHandle image) {
  const ImageDesc desc = graph.resource(image.index).image;
  for (uint32_t level = 1; level < desc.mip_levels; ++level) {
    gpu::DownsampleParams p{std::max(desc.width >> level, 1u), std::max(desc.height >> level, 1u),
                            std::max(desc.depth >> level, 1u), level};
    graph.add_pass(graph.resource(image.index).name + " mip " + std::to_string(level))
        .shader("downsample_3d")
        .push<gpu::DownsampleParams>()
        .storage_read(image, Mip{level - 1})
        .storage_write(image, Mip{level})
        .run_once()
        .execute([=](PassContext& ctx) {
          ctx.dispatch(p, PassContext::groups(p.size_x, 4), PassContext::groups(p.size_y, 4),
                       PassContext::groups(p.size_z, 4));
        });
  }
}

}  // namespace

void add_noise_bake_passes(RenderGraph& graph, const CloudTextureHandles& textures) {
  add_bake(graph, "bake_base_noise", textures.base, k_base_seed);
  add_mip_chain(graph, textures.base);
  add_bake(graph, "bake_detail_noise", textures.detail, k_detail_seed);
  add_mip_chain(graph, textures.detail);
  add_bake(graph, "bake_noise_2d", textures.noise2d, k_noise2d_seed);
}

}  // namespace nimbus
