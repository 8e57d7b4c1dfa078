// The cloud march (clouds.comp) and the clearing of its work counters.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <optional>

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

struct CloudTraceOutputs {
  ImageHandle clouds;  // rgb in-scattered light, a = 1 - transmittance
  ImageHandle depth;   // transmittance-weighted cloud distance (m), 0 where clear
  ImageHandle debug;   // density, transmittance, steps, light optical depth
};

inline void add_clear_counters_pass(RenderGraph& graph, BufferHandle counters) {
  graph.add_pass("clear counters").transfer_dst(counters).execute([=](PassContext& ctx) {
    vkCmdFillBuffer(ctx.cmd(), ctx.buffer(counters).buffer(), 0, VK_WHOLE_SIZE, 0);
  });
}

// The cloud march at width x height, or (quarter_resolution) one pixel of every 2x2 block into
// half-width, half-height images; adds its work to `counters` (see add_clear_counters_pass).
// Given `light_volume` (optimise.light_volume, light_volume_pass.h) it reads the light cone from
// it instead of sampling the cone per step.
inline CloudTraceOutputs add_cloud_trace_pass(RenderGraph& graph, BufferHandle frame_params,
                                              const CloudTextureHandles& textures,
                                              BufferHandle counters,
                                              std::optional<ImageHandle> light_volume,
                                              uint32_t width, uint32_t height,
                                              bool quarter_resolution) {
  const uint32_t scale = quarter_resolution ? 2 : 1;
  const uint32_t w = (width + scale - 1) / scale, h = (height + scale - 1) / scale;
  const ImageDesc desc{.width = w, .height = h, .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  const std::string suffix = quarter_resolution ? " (quarter)" : "";
  CloudTraceOutputs out{
      graph.create_image("clouds" + suffix, desc),
      graph.create_image("cloud depth" + suffix,
                         {.width = w, .height = h, .format = VK_FORMAT_R32_SFLOAT}),
      graph.create_image("cloud debug" + suffix, desc)};
  PassBuilder pass = graph.add_pass(quarter_resolution ? "cloud trace (quarter)" : "cloud trace");
  pass.shader(light_volume ? "clouds_light_volume" : "clouds")
      .uniform_read(frame_params)
      .sampled_read(textures.base, SamplerKind::LinearRepeat)
      .sampled_read(textures.detail, SamplerKind::LinearRepeat)
      .sampled_read(textures.noise2d, SamplerKind::LinearRepeat)
      .sampled_read(textures.weather, SamplerKind::LinearRepeat)
      .storage_write(out.clouds)
      .storage_write(out.debug)
      .storage_read_write(counters)
      .storage_write(out.depth);
  if (light_volume) pass.sampled_read(*light_volume);  // LinearClamp: the box's faces extend out
  pass.execute([=](PassContext& ctx) {
    ctx.dispatch(PassContext::groups(w, NIMBUS_TILE), PassContext::groups(h, NIMBUS_TILE));
  });
  return out;
}

}  // namespace nimbus
