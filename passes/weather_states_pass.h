// Weather over time: the scene's weather states as one persistent atlas (state i in rows
// [i * size, (i + 1) * size)), each generated or uploaded into its band, and the weather blend
// pass that makes each frame's weather map from two of them (shaders/weather_blend.comp).
// One pass a file, header only: the frame assembly (renderer/weather_over_time.cpp) calls it.
#pragma once

#include <functional>

#include "graph/gpu_graph.h"
#include "passes/passes.h"
#include "passes/texture_transfer_pass.h"
#include "passes/weather_pass.h"

namespace nimbus {

// The atlas of `count` states of `size` x `size` texels; `key` names every state's contents
// (their generation parameters or image bytes), so the states are made once per scene.
inline ImageHandle create_weather_state_atlas(RenderGraph& graph, uint32_t size, uint32_t count,
                                              const std::string& key) {
  return graph.create_persistent_image(
      "weather states", {.width = size, .height = size * count, .format = VK_FORMAT_R8G8B8A8_UNORM},
      key);
}

// Generates state `index` into its band (params.row is its first row).
inline void add_weather_state_pass(RenderGraph& graph, ImageHandle atlas, uint32_t index,
                                   const gpu::WeatherParams& params) {
  add_weather_generate_pass(graph, "weather state " + std::to_string(index), atlas, params);
}

// Copies state `index`'s image (RGBA8, size x size, in the HostWrite buffer `staging`) into its
// band.
inline void add_weather_state_upload_pass(RenderGraph& graph, ImageHandle atlas, uint32_t index,
                                          uint32_t size, BufferHandle staging) {
  graph.add_pass("upload weather state " + std::to_string(index))
      .transfer_src(staging)
      .transfer_dst(atlas)
      .execute([=](PassContext& ctx) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageOffset = {0, int32_t(index * size), 0};
        region.imageExtent = {size, size, 1};
        vkCmdCopyBufferToImage(ctx.cmd(), ctx.buffer(staging).buffer(), ctx.image(atlas).image(),
                               access_info(Access::TransferDst).layout, 1, &region);
      });
}

// The frame's weather map ("weather map", size x size), blended every frame from the atlas with
// the parameters `blend_at` gives for that frame.
inline ImageHandle add_weather_blend_pass(
    RenderGraph& graph, ImageHandle atlas, uint32_t size,
    std::function<gpu::WeatherBlendParams(uint64_t frame)> blend_at) {
  ImageHandle weather = graph.create_image(
      "weather map", {.width = size, .height = size, .format = VK_FORMAT_R8G8B8A8_UNORM});
  graph.add_pass("weather blend")
      .shader("weather_blend")
      .push<gpu::WeatherBlendParams>()
      .sampled_read(atlas, SamplerKind::NearestClamp)
      .storage_write(weather)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(blend_at(ctx.frame()), PassContext::groups(size, NIMBUS_TILE),
                     PassContext::groups(size, NIMBUS_TILE));
      });
  return weather;
}

}  // namespace nimbus
