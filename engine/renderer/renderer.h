// Offscreen rendering: owns what outlives one render (pipelines, the persistent store with the
// baked noise and the weather map, the frame runner) and renders N frames of a scene, reading the
// last one back; profiles a scene pass by pass; saves the noise volumes. The demo assembles its
// frames here too and runs them on the same runner.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "graph/persistent_store.h"
#include "renderer/cloud_textures.h"
#include "renderer/frame_graph.h"
#include "renderer/frame_runner.h"
#include "renderer/host_buffers.h"
#include "shared/gpu_params.h"
#include "timing/profile_result.h"
#include "vk/allocator.h"
#include "vk/compute_pipeline.h"
#include "vk/resources.h"

namespace nimbus {

class Context;

enum class FrameOutput {
  Hdr,  // linear RGBA16F (EXR)
  Ldr,  // tonemapped sRGB RGBA8 (PNG)
};

struct RenderResult;

struct RenderRequest {
  FrameSettings frame;
  uint32_t frames = 1;
  FrameOutput output = FrameOutput::Ldr;
  bool aliasing = true;
  // Called after every frame with that frame's image (dumping sequences, per-frame tests).
  std::function<void(uint32_t frame, const RenderResult&)> on_frame;
};

struct RenderResult {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint16_t> hdr;      // RGBA half floats, when output == Hdr
  std::vector<uint8_t> ldr;       // RGBA8 sRGB, when output == Ldr
  gpu::CloudCounters counters{};  // work of the last frame's cloud pass
  std::string plan;               // the compiled graph, as text
};

// Called after each frame with (frames done, total).
using ProgressFn = std::function<void(uint32_t, uint32_t)>;

// A frame's graph before it is built: the cloud textures and the frame's passes, and the host
// buffers made for it (staging for loaded textures). Add passes and buffers, then hand it to
// FrameRunner::build.
struct AssembledFrame {
  RenderGraph graph;
  FrameGraph frame;
  HostBuffers buffers;
};

class Renderer {
 public:
  explicit Renderer(const Context& context);
  ~Renderer();

  // Uses the noise volumes saved in `dir` (by save_noise) instead of baking them. Throws IoError
  // naming the file when one is missing, truncated or of the wrong size.
  void load_noise(const std::filesystem::path& dir);
  // The same with volumes already loaded (load_noise_files), so a command can read and check
  // them before it creates the device.
  void use_noise(NoiseFiles files) { noise_files_ = std::move(files); }
  // Bakes the noise volumes if the store does not hold them and writes them to `dir`.
  void save_noise(const std::filesystem::path& dir);

  RenderResult render(const RenderRequest& request, const ProgressFn& progress = {});

  // Throws FrameLimitError (renderer/frame_limits.h) naming the limit when the frames of
  // `request` need more than the device can address or hold; `extra_host_bytes` are host
  // buffers the caller adds (the demo's screenshot readback). No GPU work: the graph is
  // assembled and planned without allocating anything.
  void check_limits(const RenderRequest& request, VkDeviceSize extra_host_bytes = 0);

  // Renders `warmup` frames, then request.frames measured ones, timing every pass.
  ProfileResult profile(const RenderRequest& request, uint32_t warmup,
                        const ProgressFn& progress = {});

  // The graph of one frame of `settings`. Throws IoError when the scene's weather image cannot
  // be read.
  AssembledFrame assemble(const FrameSettings& settings);
  // The runner every frame of this renderer goes through; the demo runs its own frames on it.
  FrameRunner& runner() { return runner_; }
  const PersistentStore& store() const { return store_; }
  // Host buffers for a graph of one's own run on runner() (the fetch-rate probe).
  HostBuffers host_buffers() { return HostBuffers(context_, allocator_); }
  // The scene's cloud textures in a graph of one's own (the path-traced reference), from this
  // renderer's noise; throws IoError when the scene's weather image cannot be read.
  CloudTextureHandles add_textures(RenderGraph& graph, const Scene& scene, HostBuffers& buffers) {
    return add_cloud_textures(graph, scene, noise_files_, buffers);
  }
  const Context& context() const { return context_; }

 private:
  RenderResult execute(const RenderRequest& request, const ProgressFn& progress,
                       ProfileResult* profile, uint32_t warmup);
  struct RenderFrame;
  // The frames `render` and `profile` run: the frame's graph and its readbacks.
  RenderFrame assemble_render(const RenderRequest& request, HostBuffers buffers);
  AssembledFrame assemble(const FrameSettings& settings, HostBuffers buffers);

  const Context& context_;
  Allocator allocator_;
  Samplers samplers_;
  PipelineCache pipelines_;
  PersistentStore store_;
  FrameRunner runner_;
  NoiseFiles noise_files_;
};

}  // namespace nimbus
