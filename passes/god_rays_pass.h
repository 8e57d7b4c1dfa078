// God rays (god_rays.comp): volumetric, the sunlit air that cloud shadows take away along each
// view ray (through the cloud shadow map), at half resolution; the composite subtracts it.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/passes.h"

namespace nimbus {

// The shadowed air of a width x height frame, at half resolution.
inline ImageHandle add_god_rays_pass(RenderGraph& graph, BufferHandle frame_params,
                                     const AtmosphereLuts& luts, ImageHandle sky_irradiance,
                                     ImageHandle cloud_shadow_map, uint32_t width,
                                     uint32_t height) {
  const ImageDesc desc{.width = (width + 1) / 2,
                       .height = (height + 1) / 2,
                       .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  ImageHandle rays = graph.create_image("god rays", desc);
  graph.add_pass("god rays")
      .shader("god_rays")
      .storage_read(frame_params)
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
