// The sky: atmosphere, sun disc, ground and cirrus.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <memory>

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/frame_rows.h"
#include "passes/passes.h"

namespace nimbus {

// What of the sky a scene draws, fixed while its graph stands: each is a compiled variant of the
// pass's shader (shaders/shared/sky_main.glsl says why), not a run-time switch.
struct SkyVariant {
  bool preetham = false;  // sky.model = preetham
  bool cirrus = false;    // cirrus.coverage > 0
};

// The shader of a variant: sky.comp, sky_cirrus.comp, sky_preetham.comp, sky_preetham_cirrus.comp.
inline const char* sky_shader(SkyVariant v) {
  if (v.preetham) return v.cirrus ? "sky_preetham_cirrus" : "sky_preetham";
  return v.cirrus ? "sky_cirrus" : "sky";
}

// Sky, sun disc, ground and cirrus into a new HDR image, from the sky-view LUT
// (sky_view_pass.h), the transmittance LUT and the sky light at the cloud layer
// (sky_irradiance_pass.h). With `rows` (the frame's split rows, frame_rows.h) two passes draw
// it: "sky" the rows above the horizon with a pipeline that has no
// ground, "sky ground" the rest with one that has (the ground cost every pixel of the frame:
// 12 of its 33 ms at 1280x720). Without, one pass draws every row with the ground.
inline ImageHandle add_sky_pass(RenderGraph& graph, BufferHandle frame_params,
                                const CloudTextureHandles& textures, ImageHandle sky_view,
                                const AtmosphereLuts& luts, ImageHandle sky_irradiance,
                                ImageHandle cloud_shadow_map, uint32_t width, uint32_t height,
                                SkyVariant variant = {},
                                std::shared_ptr<const FrameRows> rows = nullptr) {
  ImageHandle sky = graph.create_image(
      "sky", {.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  // Rounded down to a whole tile (a few sky rows more for the ground's pipeline), unless no row
  // sees ground.
  auto split = [height](const FrameRows& r) {
    return r.first_ground_row >= height ? height : whole_tiles(r.first_ground_row);
  };
  add_row_passes(graph, {"sky", "sky ground", width, height, NIMBUS_TILE, NIMBUS_TILE}, rows, split,
                 [&](PassBuilder& pass, RowPart part) {
                   pass.shader(sky_shader(variant))
                       .specialise(0, part == RowPart::Above ? 0u : 1u)  // k_ground
                       .push<gpu::DispatchRows>()
                       .uniform_read(frame_params);
                   write_rows(pass, sky, part)
                       .sampled_read(sky_view)
                       .sampled_read(luts.transmittance)
                       .sampled_read(sky_irradiance)
                       .sampled_read(cloud_shadow_map);  // cloud_shadow_pass.h: the ground's
                   // Bindings follow the declarations: the cirrus' texture last, where only its
                   // variants have it.
                   if (variant.cirrus)
                     pass.sampled_read(textures.noise2d, SamplerKind::LinearRepeat);
                 });
  return sky;
}

}  // namespace nimbus
