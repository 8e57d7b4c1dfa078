// Assembles the passes of one frame into a render graph. The offscreen frame dump, the profiler
// and the demo all build their frames here, so they render the same picture.
#pragma once

#include <cstdint>

#include "graph/render_graph.h"
#include "io/scene.h"
#include "vk/compute_pipeline.h"

namespace nimbus {

enum class FrameOutput {
  Hdr,  // linear RGBA16F (EXR)
  Ldr,  // tonemapped sRGB RGBA8 (PNG, display)
};

struct FrameGraph {
  ImageHandle hdr;        // accumulated linear image (a history image)
  ImageHandle ldr;        // tonemapped image; invalid when the output is HDR (the pass is culled)
  BufferHandle readback;  // host-visible copy of the chosen output
};

// Adds the frame's passes for `scene` at width x height to `graph`, ending with a copy of the
// chosen output into an imported readback buffer named "readback".
FrameGraph build_frame_graph(RenderGraph& graph, PipelineCache& pipelines, const Scene& scene,
                             uint32_t width, uint32_t height, FrameOutput output);

// Bytes per pixel of the readback buffer for an output kind.
uint32_t readback_pixel_bytes(FrameOutput output);

}  // namespace nimbus
