#include "renderer/renderer.h"

#include <cstring>

#include "io/texture_files.h"
#include "nimbus_shaders.h"
#include "passes/readback_pass.h"
#include "passes/texture_transfer_pass.h"
#include "renderer/frame_limits.h"
#include "renderer/graph_memory.h"
#include "vk/context.h"

namespace nimbus {
namespace fs = std::filesystem;

Renderer::Renderer(const Context& context)
    : context_(context),
      allocator_(context),
      samplers_(context),
      pipelines_(context, &nimbus::shaders::spirv, &nimbus::shaders::reflection),
      store_(context, allocator_),
      runner_(context, allocator_, samplers_, pipelines_, store_) {}

Renderer::~Renderer() {
  runner_.reset();  // graphs before the images and memory they use
}

void Renderer::load_noise(const fs::path& dir) {
  noise_files_ = load_noise_files(dir);
}

AssembledFrame Renderer::assemble(const FrameSettings& settings) {
  return assemble(settings, HostBuffers(context_, allocator_));
}

AssembledFrame Renderer::assemble(const FrameSettings& settings, HostBuffers buffers) {
  AssembledFrame a{{}, {}, std::move(buffers)};
  CloudTextureHandles textures =
      add_cloud_textures(a.graph, settings.scene, noise_files_, a.buffers,
                         settings.painted_weather.get(), settings.live);
  a.frame = build_frame_graph(a.graph, settings, textures);
  return a;
}

RenderResult Renderer::render(const RenderRequest& request, const ProgressFn& progress) {
  return execute(request, progress, nullptr, 0);
}

ProfileResult Renderer::profile(const RenderRequest& request, uint32_t warmup,
                                const ProgressFn& progress) {
  RenderRequest all = request;
  all.frames = warmup + request.frames;
  ProfileResult result;
  RenderResult last = execute(all, progress, &result, warmup);
  result.counters = last.counters;
  return result;
}

struct Renderer::RenderFrame {
  AssembledFrame a;
  BufferHandle image, counters;
};

Renderer::RenderFrame Renderer::assemble_render(const RenderRequest& request, HostBuffers buffers) {
  const uint32_t w = request.frame.width, h = request.frame.height;
  RenderFrame out{assemble(request.frame, std::move(buffers)), {}, {}};
  AssembledFrame& a = out.a;
  const bool hdr = request.output == FrameOutput::Hdr;
  const VkDeviceSize bytes = VkDeviceSize(w) * h * (hdr ? 8 : 4);
  out.image = a.buffers.readback(a.graph, "readback", bytes);
  add_readback_pass(a.graph, hdr ? a.frame.hdr : a.frame.ldr, out.image);
  out.counters = a.buffers.readback(a.graph, "counters readback", sizeof(gpu::CloudCounters));
  add_buffer_readback_pass(a.graph, a.frame.counters, out.counters);
  return out;
}

void Renderer::check_limits(const RenderRequest& request, VkDeviceSize extra_host_bytes) {
  RenderFrame planned = assemble_render(request, HostBuffers::planning_only());
  const RenderGraph& graph = planned.a.graph;
  FrameNeeds needs = frame_needs(graph, request.aliasing, image_memory_bytes(context_, graph));
  needs.host_bytes += extra_host_bytes;
  if (auto violation = frame_limit_violation(needs, device_limits(context_)))
    throw FrameLimitError(*violation);
}

RenderResult Renderer::execute(const RenderRequest& request, const ProgressFn& progress,
                               ProfileResult* profile, uint32_t warmup) {
  const uint32_t w = request.frame.width, h = request.frame.height;
  const bool hdr = request.output == FrameOutput::Hdr;
  const VkDeviceSize bytes = VkDeviceSize(w) * h * (hdr ? 8 : 4);
  RenderFrame planned = assemble_render(request, HostBuffers(context_, allocator_));
  AssembledFrame& a = planned.a;
  const BufferHandle image_h = planned.image, counters_h = planned.counters;
  runner_.build(std::move(a.graph), std::move(a.buffers),
                {.aliasing = request.aliasing, .timing = profile != nullptr});
  if (profile) {
    profile->memory = graph_memory(runner_.gpu());
    profile->device = context_.device_name();
    profile->driver = context_.driver_info();
  }

  RenderResult result;
  result.width = w;
  result.height = h;
  auto read_back = [&] {
    const void* pixels = runner_.buffers()[image_h].mapped();
    if (hdr) {
      result.hdr.resize(bytes / 2);
      std::memcpy(result.hdr.data(), pixels, bytes);
    } else {
      result.ldr.resize(bytes);
      std::memcpy(result.ldr.data(), pixels, bytes);
    }
    std::memcpy(&result.counters, runner_.buffers()[counters_h].mapped(), sizeof result.counters);
  };
  for (uint32_t f = 0; f < request.frames; ++f) {
    const double wall_ms = runner_.run_frame();
    if (profile) {
      for (FrameTiming& t : runner_.collect_timings())
        if (t.frame >= warmup) profile->frames.push_back(std::move(t));
      if (f >= warmup) profile->wall_ms.push_back(wall_ms);
    }
    if (request.on_frame) {
      read_back();
      request.on_frame(f, result);
    }
    if (progress) progress(f + 1, request.frames);
  }
  result.plan = runner_.plan_text();
  read_back();
  runner_.reset();
  return result;
}

void Renderer::save_noise(const fs::path& dir) {
  RenderGraph graph;
  HostBuffers buffers(context_, allocator_);
  CloudTextureHandles t = add_noise_textures(graph, noise_files_, buffers);
  const ImageHandle images[3] = {t.base, t.detail, t.noise2d};
  BufferHandle downloads[3];
  for (int i = 0; i < 3; ++i) {
    const ResourceDecl image = graph.resource(images[i].index);  // a copy: readback adds one
    downloads[i] =
        buffers.readback(graph, image.name + " download", packed_mip_chain_bytes(image.image));
    add_download_pass(graph, "download " + image.name, images[i], downloads[i]);
  }
  runner_.build(std::move(graph), std::move(buffers));
  runner_.run_frame();
  for (int i = 0; i < 3; ++i) {
    const Buffer& download = runner_.buffers()[downloads[i]];
    save_noise_file(dir / noise_file_names()[i],
                    runner_.gpu().graph().resource(images[i].index).image,
                    {static_cast<const uint8_t*>(download.mapped()), download.size()});
  }
  runner_.reset();
}

}  // namespace nimbus
