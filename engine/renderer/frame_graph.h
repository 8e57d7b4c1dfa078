// Assembles the passes of one frame into a render graph. The offscreen renderer, the profiler and
// the demo all build their frames here, so they render the same picture.
#pragma once

#include <cstdint>
#include <memory>

#include "graph/render_graph.h"
#include "io/scene.h"
#include "io/texture_files.h"
#include "passes/passes.h"
#include "passes/sky_pass.h"

namespace nimbus {

struct FrameSettings {
  Scene scene;
  uint32_t width = 1280;
  uint32_t height = 720;
  uint32_t debug_view = NIMBUS_VIEW_NONE;
  // When set, every frame's parameters come from this scene as it stands then (the demo's
  // camera and time); what the graph is built from (sizes, temporal on/off, exposure) from
  // `scene`.
  std::shared_ptr<const Scene> live;
  // When set, the weather map instead of the scene's (the demo's painter).
  std::shared_ptr<const Rgba8Image> painted_weather;
  // Tests: the cloud trace without the base-darkening term (a specialisation constant of its
  // shader, cloud_trace.glsl), for the single-scattering comparison with the path-traced
  // reference.
  bool flat_bases = false;
  // The cloud trace, the reprojection and the sky leave the rows beyond the horizon to a second
  // pipeline without the code those rows cannot need (passes/frame_rows.h). Tests: false draws
  // every row with the full pipelines, to check that the split changes no pixel.
  bool split_at_horizon = true;
  // `nimbus bench`: the cloud trace and the light volume take every fetch the work counters
  // count twice (cloud_fetch, shared/cloud_density.glsl; with lightning also the flashes'
  // uncounted lookups, so the bench does not price such scenes). The picture and the counters do
  // not change; the extra time is what those fetches cost in place.
  bool fetch_twice = false;
};

struct FrameGraph {
  ImageHandle hdr;        // the frame in linear HDR
  ImageHandle ldr;        // tonemapped sRGB RGBA8
  BufferHandle counters;  // CloudCounters of this frame
};

// Adds frame-parameter upload, sky, cloud trace, reprojection (temporal) or accumulation (not),
// god rays, composite and tonemapping. The cloud textures (persistent images, see
// cloud_textures.h) must be declared, with their producers, before. Needs no GPU: the GPU graph
// creates the pipelines when it is built.
FrameGraph build_frame_graph(RenderGraph& graph, const FrameSettings& settings,
                             const CloudTextureHandles& textures);

// The sky pass's compiled variant for `scene` (passes/sky_pass.h): its sky model and cirrus. Every
// key it reads rebuilds the demo's graph when edited (structure_key in demo_command.cpp).
SkyVariant sky_variant_of(const Scene& scene);

}  // namespace nimbus
