// The passes a Nimbus frame is made of. Each add_*_pass function lives in its own file: it
// declares what the pass reads and writes (once: for a compute pass that list, in order, is also
// its shader's bindings 0, 1, 2, ...), names the shader and push-constant struct, and records its
// dispatch; the graph does the rest (pipelines, descriptors, barriers, layouts, memory, culling).
// Assembling passes needs no GPU.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "graph/render_graph.h"
#include "shared/gpu_params.h"

namespace nimbus {

// The cloud model's persistent textures (graph.create_persistent_image): made once per key and
// kept across frames and graphs.
struct CloudTextureHandles {
  ImageHandle base;     // 128^3 RGBA8 with mips: Perlin-Worley + Worley fBm
  ImageHandle detail;   // 32^3 RGBA8 with mips: Worley fBm
  ImageHandle noise2d;  // 256^2 RGBA8: curl (RG), cirrus (B)
  ImageHandle weather;  // coverage, precipitation, type
};

// The noise volumes' shapes; saved noise files must match them.
ImageDesc base_noise_desc();
ImageDesc detail_noise_desc();
ImageDesc noise_2d_desc();
// Their resource names ("base noise", "detail noise", "noise 2d"), in CloudTextureHandles order.
const std::vector<std::string>& noise_names();

// Declares the three noise volumes as persistent images, keyed by shader, seed and shape, and the
// passes that bake them and their mip chains; fills base, detail and noise2d.
void add_noise_bake_passes(RenderGraph& graph, CloudTextureHandles& textures);

// Fills the persistent image `name` from `staging`, an imported buffer in the HostWrite state
// holding `contents` (every mip level, level 0 first: a loaded noise file or weather-map image),
// keyed by those bytes; returns the image. Pass name: "upload <name>".
ImageHandle add_upload_pass(RenderGraph& graph, const std::string& name, const ImageDesc& desc,
                            std::span<const uint8_t> contents, BufferHandle staging);

// Copies every mip level of `image` into the imported host-visible `buffer` (saving noise).
void add_download_pass(RenderGraph& graph, const std::string& name, ImageHandle image,
                       BufferHandle buffer);

// Generates the weather map (persistent "weather map", params.size square, keyed by `params`)
// from tiling noise; returns it.
ImageHandle add_weather_pass(RenderGraph& graph, const gpu::WeatherParams& params);

// Computes a frame's parameters, given the previous frame's as they were uploaded (null on the
// first frame): reprojection needs last frame's camera as it was, not as recomputed.
using FrameParamsSource =
    std::function<gpu::FrameParams(uint64_t frame, const gpu::FrameParams* previous)>;

// Uploads this frame's FrameParams into a uniform buffer, which it returns.
BufferHandle add_frame_params_pass(RenderGraph& graph, FrameParamsSource params);

// Sky, sun disc, ground and cirrus into a new HDR image.
ImageHandle add_sky_pass(RenderGraph& graph, BufferHandle frame_params,
                         const CloudTextureHandles& textures, uint32_t width, uint32_t height);

struct CloudTraceOutputs {
  ImageHandle clouds;  // rgb in-scattered light, a = 1 - transmittance
  ImageHandle depth;   // transmittance-weighted cloud distance (m), 0 where clear
  ImageHandle debug;   // density, transmittance, steps, light optical depth
};

// The cloud march at width x height, or (quarter_resolution) one pixel of every 2x2 block into
// half-width, half-height images; adds its work to `counters` (see add_clear_counters_pass).
CloudTraceOutputs add_cloud_trace_pass(RenderGraph& graph, BufferHandle frame_params,
                                       const CloudTextureHandles& textures, BufferHandle counters,
                                       uint32_t width, uint32_t height, bool quarter_resolution);

// Full-resolution clouds from the quarter-resolution trace and last frame's result, which it
// keeps as a history image and returns.
ImageHandle add_reprojection_pass(RenderGraph& graph, BufferHandle frame_params,
                                  const CloudTraceOutputs& trace, uint32_t width, uint32_t height);

// Crepuscular rays from the full-resolution clouds, at half resolution.
ImageHandle add_god_rays_pass(RenderGraph& graph, BufferHandle frame_params, ImageHandle clouds);

void add_clear_counters_pass(RenderGraph& graph, BufferHandle counters);

// Full-resolution clouds over sky plus god rays, or a debug view, into a new HDR image.
ImageHandle add_composite_pass(RenderGraph& graph, ImageHandle sky, ImageHandle clouds,
                               ImageHandle god_rays, ImageHandle cloud_debug,
                               const CloudTextureHandles& textures, uint32_t debug_view,
                               glm::vec3 god_ray_color);

// Running mean over frames of `current` into a history image, which it returns; with
// `running_mean` false (a moving camera) each frame replaces the last.
ImageHandle add_accumulate_pass(RenderGraph& graph, ImageHandle current, bool running_mean);

// Exposure + Hable filmic + sRGB of `hdr` into a new RGBA8 image; `raw` skips the curve.
ImageHandle add_tonemap_pass(RenderGraph& graph, ImageHandle hdr, float exposure, bool raw);

// Blits the finished frame (tonemapped RGBA8) into the swapchain image for presentation.
void add_present_pass(RenderGraph& graph, ImageHandle frame, ImageHandle swapchain_image);

// Copies `image` (level 0) or `source` buffer into the imported host-visible `buffer` and marks
// the buffer as the frame's output, read by the host after the frame.
// `wanted`, when given, is asked at record time: the copy is skipped on frames it says no (the
// demo's screenshots), while the graph's barriers around the pass stay as planned.
void add_readback_pass(RenderGraph& graph, ImageHandle image, BufferHandle buffer,
                       std::function<bool()> wanted = {});
void add_buffer_readback_pass(RenderGraph& graph, BufferHandle source, BufferHandle buffer);

}  // namespace nimbus
