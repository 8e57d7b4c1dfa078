// The sky: atmosphere, sun disc, ground and cirrus.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/passes.h"

namespace nimbus {

// Sky, sun disc, ground and cirrus into a new HDR image, from the sky-view LUT
// (sky_view_pass.h), the transmittance LUT and the sky light at the cloud layer
// (sky_irradiance_pass.h).
inline ImageHandle add_sky_pass(RenderGraph& graph, BufferHandle frame_params,
                                const CloudTextureHandles& textures, ImageHandle sky_view,
                                const AtmosphereLuts& luts, ImageHandle sky_irradiance,
                                ImageHandle cloud_shadow_map, uint32_t width, uint32_t height) {
  ImageHandle sky = graph.create_image(
      "sky", {.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  graph.add_pass("sky")
      .shader("sky")
      .storage_read(frame_params)
      .sampled_read(textures.noise2d, SamplerKind::LinearRepeat)
      .storage_write(sky)
      .sampled_read(sky_view)
      .sampled_read(luts.transmittance)
      .sampled_read(sky_irradiance)
      .sampled_read(cloud_shadow_map)  // cloud_shadow_pass.h: shadows on the ground
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(width, NIMBUS_TILE),
                     PassContext::groups(height, NIMBUS_TILE));
      });
  return sky;
}

}  // namespace nimbus
