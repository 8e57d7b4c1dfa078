// Sky light at the cloud layer (sky_irradiance.comp): the ambient light of cloud bases and tops,
// per frame, from the same atmosphere as the sky.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"

namespace nimbus {

// 2 x 1 texels: x = 0 the mean radiance around the cloud layer's bottom (sky, haze and ground),
// x = 1 the mean radiance of the sky above its top; per unit of sunlight in space.
inline ImageHandle add_sky_irradiance_pass(RenderGraph& graph, BufferHandle frame_params,
                                           const AtmosphereLuts& luts) {
  ImageHandle ambient = graph.create_image(
      "sky irradiance", {.width = 2, .height = 1, .format = VK_FORMAT_R32G32B32A32_SFLOAT});
  graph.add_pass("sky irradiance")
      .shader("sky_irradiance")
      .uniform_read(frame_params)
      .sampled_read(luts.transmittance)
      .sampled_read(luts.multiscatter)
      .storage_write(ambient)
      .execute([=](PassContext& ctx) { ctx.dispatch(1, 1); });
  return ambient;
}

}  // namespace nimbus
