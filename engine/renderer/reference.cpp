#include "renderer/reference.h"

#include <algorithm>
#include <cstring>

#include "passes/aerial_perspective_pass.h"
#include "passes/atmosphere_luts_pass.h"
#include "passes/cloud_shadow_pass.h"
#include "passes/frame_params_pass.h"
#include "passes/readback_pass.h"
#include "passes/sky_irradiance_pass.h"
#include "passes/sky_pass.h"
#include "passes/sky_view_pass.h"
#include "renderer/frame_graph.h"
#include "renderer/frame_limits.h"
#include "renderer/frame_params.h"
#include "renderer/occupied_band.h"
#include "renderer/renderer.h"
#include "shared/cloud_math.h"

namespace nimbus {
namespace {

struct ReferenceGraph {
  RenderGraph graph;
  HostBuffers buffers;
  BufferHandle readback;
};

ReferenceGraph assemble_reference(Renderer& renderer, const ReferenceRequest& request,
                                  HostBuffers buffers) {
  ReferenceGraph out{{}, std::move(buffers), {}};
  CloudTextureHandles textures = renderer.add_textures(out.graph, request.scene, out.buffers);
  ImageHandle sum = add_reference_passes(out.graph, request, textures);
  out.readback = out.buffers.readback(out.graph, "reference readback",
                                      VkDeviceSize(request.width) * request.height * 16);
  add_readback_pass(out.graph, sum, out.readback);
  return out;
}

uint32_t dispatches_for(const ReferenceRequest& request) {
  const uint32_t per = std::max(1u, request.samples.per_dispatch);
  return (request.samples.spp + per - 1) / per;
}

}  // namespace

ImageHandle add_reference_passes(RenderGraph& graph, const ReferenceRequest& request,
                                 const CloudTextureHandles& textures) {
  const uint32_t w = request.width, h = request.height;
  const Scene scene = request.scene;
  // Every dispatch sees the scene at frame 0: the same clouds, camera and sun throughout.
  // Its cloud shadow map bakes the band the real-time frame's does; its own paths cross the whole
  // shell (shell_span in reference.comp).
  const std::shared_ptr<const ProfileBands> bands = scene_profile_bands(scene);
  BufferHandle params =
      add_frame_params_pass(graph, [scene, w, h, bands](uint64_t, const gpu::FrameParams*) {
        gpu::FrameParams p = make_frame_params(scene, w, h, 0, NIMBUS_VIEW_NONE);
        narrow_to_occupied_band(p, bands.get(), scene);
        link_previous(p, nullptr);
        return p;
      });
  AtmosphereLuts luts = add_atmosphere_lut_passes(graph, make_atmosphere_params(scene));
  ReferenceLights lights;
  lights.transmittance = luts.transmittance;
  lights.sky_view = add_sky_view_pass(graph, params, luts);
  lights.irradiance = add_sky_irradiance_pass(graph, params, luts);
  // The aerial perspective and the ground are shadowed by the clouds as in the real-time frame.
  ImageHandle shadow = add_cloud_shadow_pass(graph, params, textures, cloud_shadow_size(w, h));
  lights.aerial = add_aerial_perspective_pass(graph, params, luts, shadow);
  lights.sky = add_sky_pass(graph, params, textures, lights.sky_view, luts, lights.irradiance,
                            shadow, w, h, sky_variant_of(scene));
  return add_reference_pass(graph, params, textures, lights, w, h, request.samples);
}

uint32_t reference_samples_per_dispatch(uint32_t width, uint32_t height) {
  const uint64_t pixels = std::max<uint64_t>(1, uint64_t(width) * height);
  return static_cast<uint32_t>(std::clamp<uint64_t>(k_paths_per_dispatch / pixels, 1, 64));
}

void check_reference_limits(Renderer& renderer, const ReferenceRequest& request) {
  ReferenceGraph planned = assemble_reference(renderer, request, HostBuffers::planning_only());
  const Context& context = renderer.context();
  FrameNeeds needs = frame_needs(planned.graph, true, image_memory_bytes(context, planned.graph));
  if (auto violation = frame_limit_violation(needs, device_limits(context)))
    throw FrameLimitError(*violation);
}

ReferenceResult render_reference(Renderer& renderer, const ReferenceRequest& request,
                                 const ReferenceProgressFn& progress) {
  ReferenceGraph a = assemble_reference(renderer, request, renderer.host_buffers());
  const BufferHandle readback = a.readback;
  FrameRunner& runner = renderer.runner();
  runner.build(std::move(a.graph), std::move(a.buffers));
  const uint32_t dispatches = dispatches_for(request);
  const uint32_t per = std::max(1u, request.samples.per_dispatch);
  for (uint32_t d = 0; d < dispatches; ++d) {
    runner.run_frame();
    if (progress) progress(std::min(request.samples.spp, (d + 1) * per), request.samples.spp);
  }
  ReferenceResult result;
  result.width = request.width;
  result.height = request.height;
  result.spp = request.samples.spp;
  result.rgba.resize(size_t(request.width) * request.height * 4);
  std::memcpy(result.rgba.data(), runner.buffers()[readback].mapped(),
              result.rgba.size() * sizeof(float));
  runner.reset();
  const float inverse = 1.0f / float(std::max(1u, request.samples.spp));
  for (float& v : result.rgba) v *= inverse;
  return result;
}

}  // namespace nimbus
