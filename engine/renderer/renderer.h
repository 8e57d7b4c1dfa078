// Offscreen rendering: owns the GPU objects that outlive one render (pipelines, the baked noise
// volumes, the weather map) and renders N frames of a scene, reading the last one back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graph/gpu_graph.h"
#include "renderer/frame_graph.h"
#include "shared/gpu_params.h"
#include "timing/pass_timer.h"
#include "vk/allocator.h"
#include "vk/commands.h"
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

// What `Renderer::profile` measured.
struct ProfileResult {
  std::vector<FrameTiming> frames;   // the measured frames (after warm-up), GPU and CPU per pass
  std::vector<double> wall_ms;       // per measured frame: submission to fence, on the host
  gpu::CloudCounters counters{};     // work of the last frame's cloud pass
  VkDeviceSize transient_bytes = 0;  // transient image memory with aliasing
  VkDeviceSize transient_bytes_unaliased = 0;  // ... and without
  std::string device, driver;
};

class Renderer {
 public:
  explicit Renderer(const Context& context);
  ~Renderer();

  // Uses the noise volumes saved in `dir` (by save_noise) instead of baking them. Throws IoError
  // naming the file when one is missing, truncated or of the wrong size.
  void load_noise(const std::filesystem::path& dir);
  // Bakes the noise volumes if needed and writes them to `dir`.
  void save_noise(const std::filesystem::path& dir);

  RenderResult render(const RenderRequest& request, const ProgressFn& progress = {});

  // Renders `warmup` frames, then request.frames measured ones, timing every pass.
  ProfileResult profile(const RenderRequest& request, uint32_t warmup,
                        const ProgressFn& progress = {});

  // For interactive use: the frame's graph with the cloud textures imported (baked or uploaded
  // on its first frame if needed), then `extend`'s passes (present, UI, readbacks), built.
  // `bind` binds what `extend` imported. Call textures_ready() after its first frame ran.
  struct LiveGraph {
    std::unique_ptr<GpuGraph> gpu;
    FrameGraph frame;
    std::vector<std::unique_ptr<Buffer>> staging;
  };
  std::unique_ptr<LiveGraph> build_live(
      const FrameSettings& settings,
      const std::function<void(RenderGraph&, const FrameGraph&)>& extend,
      const std::function<void(GpuGraph&)>& bind);
  void textures_ready();

  static ImageDesc base_noise_desc();
  static ImageDesc detail_noise_desc();
  static ImageDesc noise_2d_desc();

 private:
  struct Noise;
  CloudTextureHandles import_textures(RenderGraph& graph, const Scene& scene,
                                      std::vector<std::unique_ptr<Buffer>>& staging);
  RenderResult execute(const RenderRequest& request, const ProgressFn& progress,
                       ProfileResult* profile, uint32_t warmup);
  // Binds the noise volumes, the weather map and the staging buffers import_textures made.
  void bind_textures(GpuGraph& gpu, const std::vector<std::unique_ptr<Buffer>>& staging);
  void run(RenderGraph graph, uint32_t frames, bool aliasing,
           const std::function<void(uint32_t)>& after_frame,
           const std::vector<std::unique_ptr<Buffer>>& staging,
           const std::function<void(class GpuGraph&)>& bind, std::string* plan_text,
           ProfileResult* profile = nullptr, uint32_t warmup = 0);

  const Context& context_;
  Allocator allocator_;
  Samplers samplers_;
  PipelineCache pipelines_;
  CommandRunner commands_;
  std::unique_ptr<Noise> noise_;
};

}  // namespace nimbus
