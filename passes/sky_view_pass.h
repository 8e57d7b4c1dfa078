// The sky-view LUT (atmosphere_sky_view.comp): the sky from the camera's altitude, per frame.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"

namespace nimbus {

// 192 x 108 texels: azimuth from the sun (0..180 degrees) by zenith angle, crowded toward the sun
// and the horizon (shared/atmosphere.h), so it stays sharp where the sky changes fastest.
inline constexpr uint32_t k_sky_view_w = 192, k_sky_view_h = 108;

inline ImageHandle add_sky_view_pass(RenderGraph& graph, BufferHandle frame_params,
                                     const AtmosphereLuts& luts) {
  ImageHandle sky_view = graph.create_image(
      "sky view lut",
      {.width = k_sky_view_w, .height = k_sky_view_h, .format = VK_FORMAT_R32G32B32A32_SFLOAT});
  graph.add_pass("sky view lut")
      .shader("atmosphere_sky_view")
      .uniform_read(frame_params)
      .sampled_read(luts.transmittance)
      .sampled_read(luts.multiscatter)
      .storage_write(sky_view)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(k_sky_view_w, NIMBUS_TILE),
                     PassContext::groups(k_sky_view_h, NIMBUS_TILE));
      });
  return sky_view;
}

}  // namespace nimbus
