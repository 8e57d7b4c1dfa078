#include "renderer/frame_graph.h"

#include <memory>
#include <optional>

#include "passes/accumulate_pass.h"
#include "passes/aerial_perspective_pass.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/cloud_shadow_pass.h"
#include "passes/cloud_trace_pass.h"
#include "passes/composite_pass.h"
#include "passes/frame_params_pass.h"
#include "passes/god_rays_pass.h"
#include "passes/light_volume_pass.h"
#include "passes/reprojection_pass.h"
#include "passes/sky_irradiance_pass.h"
#include "passes/sky_pass.h"
#include "passes/sky_view_pass.h"
#include "passes/tonemap_pass.h"
#include "renderer/frame_params.h"
#include "renderer/occupied_band.h"

namespace nimbus {

SkyVariant sky_variant_of(const Scene& scene) {
  return {.preetham = scene.sky.model == "preetham", .cirrus = scene.cirrus.coverage > 0.0f};
}

FrameGraph build_frame_graph(RenderGraph& graph, const FrameSettings& settings,
                             const CloudTextureHandles& textures) {
  const uint32_t w = settings.width, h = settings.height;
  const Scene& scene = settings.scene;
  const bool temporal = scene.temporal.enabled;
  FrameGraph frame;
  // The atmosphere's LUTs are baked (and keyed) with the sky.* keys of the scene the graph is
  // built from, so every frame's shaders read that atmosphere too, whatever the live scene says:
  // a live sky.* edit takes effect when the graph is rebuilt (the demo rebuilds on any edit but
  // the camera's and the time's), never as LUTs of one atmosphere read as another.
  const gpu::AtmosphereParams atmosphere = make_atmosphere_params(scene);
  // The frame's split rows, from its parameters as the frame-params pass (recorded first) makes
  // them, for the passes whose dispatch follows the camera (their split at the horizon).
  auto rows =
      std::make_shared<FrameRows>(FrameRows{.first_ground_row = 0, .first_cloudless_row = h});
  const std::shared_ptr<const FrameRows> split = settings.split_at_horizon ? rows : nullptr;
  // Where the LUT bound to the trace (the one of the scene the graph is built from) can put cloud.
  const std::shared_ptr<const ProfileBands> bands = scene_profile_bands(scene);
  BufferHandle params = add_frame_params_pass(
      graph, [settings, atmosphere, rows, bands](uint64_t f, const gpu::FrameParams* previous) {
        const Scene& now = settings.live ? *settings.live : settings.scene;
        gpu::FrameParams p = make_frame_params(scene_at_frame(now, f), settings.width,
                                               settings.height, f, settings.debug_view);
        narrow_to_occupied_band(p, bands.get(), now);
        p.atmosphere = atmosphere;
        link_previous(p, previous, !now.weather_states.empty());
        *rows = frame_rows(p, settings.height);
        return p;
      });
  frame.counters = graph.create_buffer("cloud counters", {sizeof(gpu::CloudCounters)});
  add_clear_counters_pass(graph, frame.counters);
  // The atmosphere: LUTs baked when the sky.* keys change, then the per-frame sky view, sky light
  // at the cloud layer and aerial perspective.
  AtmosphereLuts luts = add_atmosphere_lut_passes(graph, atmosphere);
  ImageHandle sky_view = add_sky_view_pass(graph, params, luts);
  ImageHandle irradiance = add_sky_irradiance_pass(graph, params, luts);
  // The clouds' shadow toward the sun, top-down: it shades the ground, the aerial perspective
  // and the air along each view ray (god rays).
  ImageHandle shadow = add_cloud_shadow_pass(graph, params, textures, cloud_shadow_size(w, h));
  ImageHandle aerial = add_aerial_perspective_pass(graph, params, luts, shadow);
  ImageHandle sky = add_sky_pass(graph, params, textures, sky_view, luts, irradiance, shadow, w, h,
                                 sky_variant_of(scene), split);
  std::optional<ImageHandle> light;
  if (scene.optimise.light_volume)
    light = add_light_volume_pass(graph, params, textures, frame.counters, light_volume_size(w, h),
                                  settings.fetch_twice);
  CloudTraceOutputs trace = add_cloud_trace_pass(graph, params, textures, frame.counters, light,
                                                 {luts.transmittance, irradiance, aerial}, w, h,
                                                 temporal ? uint32_t(scene.temporal.block) : 1,
                                                 {.flags = switch_flags(scene),
                                                  .lightning = scene.lightning.enabled,
                                                  .profiles = names_profiles(scene),
                                                  .flat_bases = settings.flat_bases,
                                                  .fetch_twice = settings.fetch_twice},
                                                 split);
  ImageHandle clouds =
      temporal ? add_reprojection_pass(graph, params, trace, w, h, uint32_t(scene.temporal.block),
                                       scene.lightning.enabled, split)
               : trace.clouds;
  ImageHandle rays = add_god_rays_pass(graph, params, luts, irradiance, shadow, w, h);
  ImageHandle composite =
      add_composite_pass(graph, sky, clouds, rays, trace.debug, textures, settings.debug_view);
  if (temporal) {
    frame.hdr = composite;
  } else {
    // Without reprojection, a static camera's frames accumulate into their mean.
    bool moving =
        scene.path.yaw_dps != 0 || scene.path.pitch_dps != 0 || scene.path.forward_mps != 0;
    frame.hdr = add_accumulate_pass(graph, composite, !moving);
  }
  frame.ldr = add_tonemap_pass(graph, frame.hdr, scene.tonemap.exposure,
                               settings.debug_view != NIMBUS_VIEW_NONE);
  return frame;
}

}  // namespace nimbus
