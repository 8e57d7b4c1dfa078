// The path-traced reference (reference.comp): adds samples of every pixel to a float sum kept in
// a history image, one dispatch a frame, so a long render is many short dispatches.
// One pass a file, header only: the reference's graph (renderer/reference_graph.cpp) includes it.
#pragma once

#include <algorithm>

#include "graph/gpu_graph.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/passes.h"
#include "shared/reference_params.h"

namespace nimbus {

// What the reference pass reads besides the cloud textures: the atmosphere and the sky image.
struct ReferenceLights {
  ImageHandle transmittance;  // atmosphere_luts_pass.h
  ImageHandle sky_view;       // sky_view_pass.h
  ImageHandle irradiance;     // sky_irradiance_pass.h (the exposure's gain)
  ImageHandle aerial;         // aerial_perspective_pass.h
  ImageHandle sky;            // sky_pass.h: what a path that hits no cloud sees
};

// Frame f adds samples [f * per_dispatch, min((f + 1) * per_dispatch, spp)) after `first_sample`
// (the samples a resumed render already holds). Returns the sum image (RGBA32F): rgb radiance,
// a paths that hit cloud, summed over the samples so far.
struct ReferenceSamples {
  uint32_t spp = 1;           // samples a pixel this render adds
  uint32_t per_dispatch = 1;  // at most this many a dispatch
  uint32_t first_sample = 0;
  uint32_t max_bounces = 64;
  glm::vec4 environment{0.0f};  // furnace mode (reference_params.h) when w > 0
  bool sky_light = true;        // false: only the sun lights scattered paths
  float phase_scale = 1.0f;     // 1 / the model phase's integral (cloud_phase_scale)
};

inline ImageHandle add_reference_pass(RenderGraph& graph, BufferHandle frame_params,
                                      const CloudTextureHandles& textures,
                                      const ReferenceLights& lights, uint32_t width,
                                      uint32_t height, const ReferenceSamples& samples) {
  ImageHandle sum = graph.create_history_image(
      "reference sum", {.width = width, .height = height, .format = VK_FORMAT_R32G32B32A32_SFLOAT});
  graph.add_pass("reference")
      .shader("reference")
      .push<gpu::ReferenceParams>()
      .uniform_read(frame_params)
      .sampled_read(textures.base, SamplerKind::LinearRepeat)
      .sampled_read(textures.detail, SamplerKind::LinearRepeat)
      .sampled_read(textures.noise2d, SamplerKind::LinearRepeat)
      .sampled_read(textures.weather, SamplerKind::LinearRepeat)
      .sampled_read(lights.transmittance)
      .sampled_read(lights.sky_view)
      .sampled_read(lights.irradiance)
      .sampled_read(lights.aerial)
      .sampled_read(lights.sky)
      .history_read(sum)
      .storage_write(sum)
      .sampled_read(textures.profiles)
      .execute([=](PassContext& ctx) {
        const uint64_t done = ctx.frame() * samples.per_dispatch;
        gpu::ReferenceParams p{};
        p.environment = samples.environment;
        p.width = width;
        p.height = height;
        p.first_sample = samples.first_sample + static_cast<uint32_t>(done);
        // A frame past the last sample adds none: it carries the sum over.
        p.samples = done >= samples.spp ? 0u
                                        : static_cast<uint32_t>(std::min<uint64_t>(
                                              samples.per_dispatch, samples.spp - done));
        p.max_bounces = samples.max_bounces;
        p.first = ctx.frame() == 0 ? 1u : 0u;
        p.sky_light = samples.sky_light ? 1u : 0u;
        p.phase_scale = samples.phase_scale;
        ctx.dispatch(p, PassContext::groups(width, NIMBUS_TILE),
                     PassContext::groups(height, NIMBUS_TILE));
      });
  return sum;
}

}  // namespace nimbus
