// The path-traced reference of a scene (reference.comp): its graph — the real-time frame's
// cloud textures, frame parameters, atmosphere LUTs and sky image, then the reference pass
// summing samples into a float history image — and the loop that runs it, one short dispatch a
// frame, reading the mean back at the end.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "io/scene.h"
#include "passes/reference_pass.h"

namespace nimbus {

class Renderer;

struct ReferenceRequest {
  Scene scene;
  uint32_t width = 160;
  uint32_t height = 90;
  ReferenceSamples samples;  // spp, max_bounces, first_sample, furnace environment
};

struct ReferenceResult {
  uint32_t width = 0, height = 0;
  uint32_t spp = 0;         // samples a pixel in `rgba` (this render's)
  std::vector<float> rgba;  // the mean: rgb radiance (scene units), a fraction of paths in cloud
};

// The reference's passes after the cloud textures (declared with their producers before):
// frame parameters, atmosphere LUTs, sky image, the reference pass. Returns the sum image. No
// GPU needed (the shader-binding test checks it).
ImageHandle add_reference_passes(RenderGraph& graph, const ReferenceRequest& request,
                                 const CloudTextureHandles& textures);

// Samples a dispatch takes so that one dispatch traces about k_paths_per_dispatch paths
// (16384: a few hundred milliseconds on lavapipe at the shipped scenes' densities), 1 to 64.
constexpr uint64_t k_paths_per_dispatch = 16384;
uint32_t reference_samples_per_dispatch(uint32_t width, uint32_t height);

// Called after each dispatch with (samples a pixel done, total).
using ReferenceProgressFn = std::function<void(uint32_t, uint32_t)>;

// Throws FrameLimitError when the reference's graph at this size does not fit the device
// (nothing is allocated).
void check_reference_limits(Renderer& renderer, const ReferenceRequest& request);

ReferenceResult render_reference(Renderer& renderer, const ReferenceRequest& request,
                                 const ReferenceProgressFn& progress = {});

}  // namespace nimbus
