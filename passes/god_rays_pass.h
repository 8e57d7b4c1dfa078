// God rays (god_rays.comp): volumetric, the sunlit air that cloud shadows take away along each
// view ray (through the cloud shadow map), at 1/8 x 1/2 resolution; the composite subtracts it.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/passes.h"

namespace nimbus {

// One god-ray pixel per k_god_rays_scale x k_god_rays_scale_y frame pixels (8 wide, 2 tall). The
// shadowed air is smooth across the screen but for two things: the shadows' edges, which the
// map's texels (160 m or more) soften already, and the horizon, where the rays below it end on
// the ground a short way off and the shadowed air drops steeply: 4 rows tall left a bright seam
// there (rain at 320x180: 38 dB against the old half-resolution march), 2 rows do not (64 dB).
// At half resolution the pass took 72 ms of a 720p frame; this, with god_rays.comp's cheaper
// samples, ~1/6 of that. The composite's bilinear upsampling averages the per-pixel dither.
inline constexpr uint32_t k_god_rays_scale = 8, k_god_rays_scale_y = 2;

// The shadowed air of a width x height frame, 1/8 as wide and 1/2 as tall.
inline ImageHandle add_god_rays_pass(RenderGraph& graph, BufferHandle frame_params,
                                     const AtmosphereLuts& luts, ImageHandle sky_irradiance,
                                     ImageHandle cloud_shadow_map, uint32_t width,
                                     uint32_t height) {
  const ImageDesc desc{.width = (width + k_god_rays_scale - 1) / k_god_rays_scale,
                       .height = (height + k_god_rays_scale_y - 1) / k_god_rays_scale_y,
                       .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  ImageHandle rays = graph.create_image("god rays", desc);
  graph.add_pass("god rays")
      .shader("god_rays")
      .uniform_read(frame_params)
      .sampled_read(luts.transmittance)
      .sampled_read(sky_irradiance)
      .sampled_read(cloud_shadow_map)
      .storage_write(rays)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(desc.width, NIMBUS_TILE),
                     PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return rays;
}

}  // namespace nimbus
