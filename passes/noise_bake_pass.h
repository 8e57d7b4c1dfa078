// The noise volumes: their shapes, and the passes that bake them and their mip chains.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {
namespace noise_bake_detail {

constexpr uint32_t k_base_seed = 1, k_detail_seed = 2, k_noise2d_seed = 3;

// The persistent volume `name` and the pass that bakes its level 0; keyed by everything that
// pass reads: the shader, the seed and the shape (the mip passes follow from the shape).
inline ImageHandle add_bake(RenderGraph& graph, const char* shader, const std::string& name,
                            const ImageDesc& desc, uint32_t seed) {
  const std::string key = std::string(shader) + " seed " + std::to_string(seed) + " " +
                          std::to_string(desc.width) + "x" + std::to_string(desc.height) + "x" +
                          std::to_string(desc.depth) + " mips " + std::to_string(desc.mip_levels) +
                          " " + format_name(desc.format);
  ImageHandle image = graph.create_persistent_image(name, desc, key);
  const bool volume = desc.is_3d();
  graph.add_pass(std::string("bake ") + graph.resource(image.index).name)
      .shader(shader)
      .push<gpu::NoiseBakeParams>()
      .storage_write(image, Mip{0})
      .execute([=](PassContext& ctx) {
        gpu::NoiseBakeParams p{desc.width, seed};
        ctx.dispatch(p,
                     PassContext::groups(desc.width, volume ? NIMBUS_VOLUME_GROUP_X : NIMBUS_TILE),
                     PassContext::groups(desc.height, volume ? NIMBUS_VOLUME_GROUP_Y : NIMBUS_TILE),
                     volume ? PassContext::groups(desc.depth, NIMBUS_VOLUME_GROUP_Z) : 1);
      });
  return image;
}

// One pass per level: each reads level - 1 and writes level of the same image (two declarations
// of one resource, bindings 0 and 1), so the graph puts a barrier between levels.
inline void add_mip_chain(RenderGraph& graph, ImageHandle image) {
  const ImageDesc desc = graph.resource(image.index).image;
  for (uint32_t level = 1; level < desc.mip_levels; ++level) {
    gpu::DownsampleParams p{std::max(desc.width >> level, 1u), std::max(desc.height >> level, 1u),
                            std::max(desc.depth >> level, 1u), level};
    graph.add_pass(graph.resource(image.index).name + " mip " + std::to_string(level))
        .shader("downsample_3d")
        .push<gpu::DownsampleParams>()
        .storage_read(image, Mip{level - 1})
        .storage_write(image, Mip{level})
        .execute([=](PassContext& ctx) {
          ctx.dispatch(p, PassContext::groups(p.size_x, NIMBUS_VOLUME_GROUP_X),
                       PassContext::groups(p.size_y, NIMBUS_VOLUME_GROUP_Y),
                       PassContext::groups(p.size_z, NIMBUS_VOLUME_GROUP_Z));
        });
  }
}

}  // namespace noise_bake_detail

// The noise volumes' shapes; saved noise files must match them.
inline ImageDesc base_noise_desc() {
  return {.width = 128,
          .height = 128,
          .depth = 128,
          .mip_levels = 8,
          .format = VK_FORMAT_R8G8B8A8_UNORM};
}
inline ImageDesc detail_noise_desc() {
  return {
      .width = 32, .height = 32, .depth = 32, .mip_levels = 6, .format = VK_FORMAT_R8G8B8A8_UNORM};
}
inline ImageDesc noise_2d_desc() {
  return {.width = 256, .height = 256, .format = VK_FORMAT_R8G8B8A8_UNORM};
}
// Their resource names ("base noise", "detail noise", "noise 2d"), in CloudTextureHandles order.
inline const std::vector<std::string>& noise_names() {
  static const std::vector<std::string> names = {"base noise", "detail noise", "noise 2d"};
  return names;
}

// Declares the three noise volumes as persistent images, keyed by shader, seed and shape, and the
// passes that bake them and their mip chains; fills base, detail and noise2d.
inline void add_noise_bake_passes(RenderGraph& graph, CloudTextureHandles& textures) {
  textures.base = noise_bake_detail::add_bake(graph, "bake_base_noise", noise_names()[0],
                                              base_noise_desc(), noise_bake_detail::k_base_seed);
  noise_bake_detail::add_mip_chain(graph, textures.base);
  textures.detail =
      noise_bake_detail::add_bake(graph, "bake_detail_noise", noise_names()[1], detail_noise_desc(),
                                  noise_bake_detail::k_detail_seed);
  noise_bake_detail::add_mip_chain(graph, textures.detail);
  textures.noise2d = noise_bake_detail::add_bake(
      graph, "bake_noise_2d", noise_names()[2], noise_2d_desc(), noise_bake_detail::k_noise2d_seed);
}

}  // namespace nimbus
