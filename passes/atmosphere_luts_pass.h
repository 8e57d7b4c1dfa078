// The atmosphere's LUTs that depend on the atmosphere alone (the sky.* keys): transmittance and
// multiple scattering. Persistent images keyed by the atmosphere's parameters, so they are baked
// on the first frame and again only when a sky.* key changes.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

struct AtmosphereLuts {
  ImageHandle transmittance;  // 256 x 64: transmittance to space by (view cosine, radius)
  ImageHandle multiscatter;   // 32 x 32: multiply scattered light by (sun cosine, radius)
};

inline constexpr uint32_t k_transmittance_lut_w = 256, k_transmittance_lut_h = 64;
inline constexpr uint32_t k_multiscatter_lut_size = 32;

inline AtmosphereLuts add_atmosphere_lut_passes(RenderGraph& graph,
                                                const gpu::AtmosphereParams& params) {
  AtmosphereLuts luts;
  // Both bakes read nothing but the parameters (and the first bake's result), so they are the key.
  luts.transmittance = graph.create_persistent_image("transmittance lut",
                                                     {.width = k_transmittance_lut_w,
                                                      .height = k_transmittance_lut_h,
                                                      .format = VK_FORMAT_R32G32B32A32_SFLOAT},
                                                     params_key("transmittance lut", params));
  graph.add_pass("transmittance lut")
      .shader("atmosphere_transmittance")
      .push<gpu::AtmosphereParams>()
      .storage_write(luts.transmittance)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(params, PassContext::groups(k_transmittance_lut_w, NIMBUS_TILE),
                     PassContext::groups(k_transmittance_lut_h, NIMBUS_TILE));
      });
  luts.multiscatter = graph.create_persistent_image("multiscatter lut",
                                                    {.width = k_multiscatter_lut_size,
                                                     .height = k_multiscatter_lut_size,
                                                     .format = VK_FORMAT_R32G32B32A32_SFLOAT},
                                                    params_key("multiscatter lut", params));
  graph.add_pass("multiscatter lut")
      .shader("atmosphere_multiscatter")
      .push<gpu::AtmosphereParams>()
      .sampled_read(luts.transmittance)
      .storage_write(luts.multiscatter)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(params, PassContext::groups(k_multiscatter_lut_size, NIMBUS_TILE),
                     PassContext::groups(k_multiscatter_lut_size, NIMBUS_TILE));
      });
  return luts;
}

}  // namespace nimbus
