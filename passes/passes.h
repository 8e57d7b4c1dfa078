// The passes Nimbus's frames are made of. Each add_*_pass function lives in its own file next to
// nothing else: it declares what the pass reads and writes and records its dispatch; the graph
// does the rest (barriers, layouts, memory).
#pragma once

#include "graph/render_graph.h"
#include "shared/gpu_params.h"
#include "vk/compute_pipeline.h"

namespace nimbus {

// Placeholder sky (until the cloud model): writes a new HDR image. `params.jitter` is replaced
// per frame by a Halton (2, 3) sub-pixel offset.
ImageHandle add_placeholder_sky_pass(RenderGraph& graph, PipelineCache& pipelines,
                                     const gpu::SkyParams& params);

// 3x3 tent blur of `source` (sampled) into a new transient image of the same description.
ImageHandle add_blur_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle source);

// Running mean over frames of `current` into a history image, which it returns.
ImageHandle add_accumulate_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle current);

// Exposure + Hable filmic + sRGB of `hdr` into a new RGBA8 image.
ImageHandle add_tonemap_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle hdr,
                             float exposure);

// Copies `image` into the imported host-visible `buffer` and marks the buffer as the frame's
// output, read by the host after the frame.
void add_readback_pass(RenderGraph& graph, ImageHandle image, BufferHandle buffer);

}  // namespace nimbus
