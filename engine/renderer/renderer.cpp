#include "renderer/renderer.h"

#include <cstring>

#include "graph/gpu_graph.h"
#include "io/texture_files.h"
#include "nimbus_shaders.h"
#include "renderer/frame_params.h"
#include "vk/context.h"

namespace nimbus {
namespace fs = std::filesystem;

namespace {
constexpr VkImageUsageFlags k_texture_usage =
    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
    VK_IMAGE_USAGE_TRANSFER_DST_BIT;
const char* const k_noise_files[3] = {"base.nvol", "detail.nvol", "noise2d.nvol"};
}  // namespace

// The persistent textures and what is known about their contents.
struct Renderer::Noise {
  Image images[3];                            // base, detail, 2D
  bool ready = false;                         // baked or uploaded, left in sampled-read state
  std::vector<std::vector<uint8_t>> pending;  // loaded from files, to upload on the next render
  Image weather;
  std::string weather_key;  // what the weather map holds; empty: nothing yet
};

ImageDesc Renderer::base_noise_desc() {
  return {.width = 128,
          .height = 128,
          .depth = 128,
          .mip_levels = 8,
          .format = VK_FORMAT_R8G8B8A8_UNORM};
}
ImageDesc Renderer::detail_noise_desc() {
  return {
      .width = 32, .height = 32, .depth = 32, .mip_levels = 6, .format = VK_FORMAT_R8G8B8A8_UNORM};
}
ImageDesc Renderer::noise_2d_desc() {
  return {.width = 256, .height = 256, .format = VK_FORMAT_R8G8B8A8_UNORM};
}

Renderer::Renderer(const Context& context)
    : context_(context),
      allocator_(context),
      samplers_(context),
      pipelines_(context, &nimbus::shaders::spirv, &nimbus::shaders::reflection),
      commands_(context),
      noise_(std::make_unique<Noise>()) {
  const ImageDesc descs[3] = {base_noise_desc(), detail_noise_desc(), noise_2d_desc()};
  const char* names[3] = {"base noise", "detail noise", "noise 2d"};
  for (int i = 0; i < 3; ++i) {
    noise_->images[i] = Image(context, descs[i], k_texture_usage, names[i]);
    noise_->images[i].allocate(allocator_);
  }
}

Renderer::~Renderer() = default;

void Renderer::load_noise(const fs::path& dir) {
  const ImageDesc descs[3] = {base_noise_desc(), detail_noise_desc(), noise_2d_desc()};
  std::vector<std::vector<uint8_t>> data;
  for (int i = 0; i < 3; ++i) data.push_back(load_noise_file(dir / k_noise_files[i], descs[i]));
  noise_->pending = std::move(data);
  noise_->ready = false;
}

CloudTextureHandles Renderer::import_textures(RenderGraph& graph, const Scene& scene,
                                              std::vector<std::unique_ptr<Buffer>>& staging) {
  auto state = [](bool ready) { return ready ? std::optional(Access::SampledRead) : std::nullopt; };
  CloudTextureHandles t;
  ImageHandle* handles[3] = {&t.base, &t.detail, &t.noise2d};
  for (int i = 0; i < 3; ++i)
    *handles[i] = graph.import_image(noise_->images[i].name(), noise_->images[i].desc(),
                                     state(noise_->ready));
  auto add_staging = [&](const std::string& name, std::span<const uint8_t> bytes) {
    staging.push_back(std::make_unique<Buffer>(context_, allocator_, bytes.size(),
                                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                               MemoryUse::HostUpload, name));
    std::memcpy(staging.back()->mapped(), bytes.data(), bytes.size());
    return graph.import_buffer(name, {bytes.size()}, Access::HostWrite);
  };
  if (!noise_->ready) {
    if (!noise_->pending.empty()) {
      for (int i = 0; i < 3; ++i)
        add_upload_pass(graph, "upload " + noise_->images[i].name(), *handles[i],
                        add_staging(noise_->images[i].name() + " staging", noise_->pending[i]));
    } else {
      add_noise_bake_passes(graph, t);
    }
  }

  // The weather map: an image named by the scene, or generated from its parameters.
  std::string key;
  ImageDesc desc{.width = 512, .height = 512, .format = VK_FORMAT_R8G8B8A8_UNORM};
  Rgba8Image loaded;
  if (!scene.weather.image.empty()) {
    fs::path path = scene.folder / scene.weather.image;
    loaded = load_weather_image(path);
    desc.width = loaded.width;
    desc.height = loaded.height;
    key = "image " + path.string();
  } else {
    gpu::WeatherParams p = make_weather_params(scene, desc.width);
    key = "generated " + std::to_string(p.seed) + " " + std::to_string(p.cells) + " " +
          std::to_string(p.bias.x) + " " + std::to_string(p.bias.y) + " " +
          std::to_string(p.bias.z);
  }
  bool weather_ready = key == noise_->weather_key && noise_->weather.desc() == desc;
  if (!(noise_->weather.desc() == desc) || !noise_->weather.image()) {
    noise_->weather = Image(context_, desc, k_texture_usage, "weather map");
    noise_->weather.allocate(allocator_);
  }
  t.weather = graph.import_image("weather map", desc, state(weather_ready));
  if (!weather_ready) {
    if (!loaded.pixels.empty())
      add_upload_pass(graph, "upload weather map", t.weather,
                      add_staging("weather staging", loaded.pixels));
    else
      add_weather_pass(graph, t.weather, make_weather_params(scene, desc.width));
  }
  noise_->weather_key = key;
  // Every texture ends the frame ready for sampling, the state later graphs import it in.
  for (ImageHandle h : {t.base, t.detail, t.noise2d, t.weather})
    graph.mark_output(h, Access::SampledRead);
  return t;
}

void Renderer::run(RenderGraph graph, uint32_t frames, bool aliasing,
                   const std::function<void(uint32_t)>& after_frame,
                   const std::vector<std::unique_ptr<Buffer>>& staging,
                   const std::function<void(GpuGraph&)>& bind, std::string* plan_text,
                   ProfileResult* profile, uint32_t warmup) {
  GpuGraph gpu(context_, allocator_, samplers_, pipelines_, std::move(graph));
  bind_textures(gpu, staging);
  bind(gpu);
  gpu.build({.aliasing = aliasing});
  std::unique_ptr<PassTimer> timer;
  if (profile) {
    timer =
        std::make_unique<PassTimer>(context_, static_cast<uint32_t>(gpu.graph().passes().size()));
    gpu.set_pass_hook(timer->hook(gpu));
    profile->transient_bytes = gpu.plan().transient_bytes;
    profile->transient_bytes_unaliased = gpu.plan().transient_bytes_unaliased;
    profile->device = context_.device_name();
    profile->driver = context_.driver_info();
  }
  for (uint32_t f = 0; f < frames; ++f) {
    VkCommandBuffer cmd = commands_.begin();
    if (timer) timer->begin_frame(cmd, f);
    gpu.record(cmd, f);
    if (timer) timer->end_frame(cmd);
    const double submit_ms = timer ? timer->submitted() : 0;
    commands_.submit_and_wait();
    if (timer) {
      double wall = timer->host_ms() - submit_ms;
      for (FrameTiming& t : timer->collect())
        if (t.frame >= warmup) profile->frames.push_back(std::move(t));
      if (f >= warmup) profile->wall_ms.push_back(wall);
    }
    if (after_frame) after_frame(f);
  }
  textures_ready();
  if (plan_text) *plan_text = describe(gpu.graph(), gpu.plan());
}

void Renderer::bind_textures(GpuGraph& gpu, const std::vector<std::unique_ptr<Buffer>>& staging) {
  for (int i = 0; i < 3; ++i)
    gpu.bind_import(
        ImageHandle{static_cast<uint32_t>(gpu.graph().find_resource(noise_->images[i].name()))},
        noise_->images[i]);
  gpu.bind_import(ImageHandle{static_cast<uint32_t>(gpu.graph().find_resource("weather map"))},
                  noise_->weather);
  // Staging buffers are imported under their own names by import_textures.
  for (const auto& b : staging)
    gpu.bind_import(BufferHandle{static_cast<uint32_t>(gpu.graph().find_resource(b->name()))}, *b);
}

void Renderer::textures_ready() {
  noise_->ready = true;
  noise_->pending.clear();
}

std::unique_ptr<Renderer::LiveGraph> Renderer::build_live(
    const FrameSettings& settings,
    const std::function<void(RenderGraph&, const FrameGraph&)>& extend,
    const std::function<void(GpuGraph&)>& bind) {
  auto live = std::make_unique<LiveGraph>();
  RenderGraph graph;
  CloudTextureHandles textures = import_textures(graph, settings.scene, live->staging);
  live->frame = build_frame_graph(graph, settings, textures);
  extend(graph, live->frame);
  live->gpu =
      std::make_unique<GpuGraph>(context_, allocator_, samplers_, pipelines_, std::move(graph));
  bind_textures(*live->gpu, live->staging);
  bind(*live->gpu);
  live->gpu->build();
  return live;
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

RenderResult Renderer::execute(const RenderRequest& request, const ProgressFn& progress,
                               ProfileResult* profile, uint32_t warmup) {
  const uint32_t w = request.frame.width, h = request.frame.height;
  RenderGraph graph;
  std::vector<std::unique_ptr<Buffer>> staging;
  CloudTextureHandles textures = import_textures(graph, request.frame.scene, staging);
  FrameGraph frame = build_frame_graph(graph, request.frame, textures);

  const VkDeviceSize bytes = VkDeviceSize(w) * h * (request.output == FrameOutput::Hdr ? 8 : 4);
  Buffer readback(context_, allocator_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  MemoryUse::HostReadback, "readback");
  Buffer counters(context_, allocator_, sizeof(gpu::CloudCounters),
                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostReadback, "counters readback");
  BufferHandle readback_h = graph.import_buffer("readback", {bytes});
  add_readback_pass(graph, request.output == FrameOutput::Hdr ? frame.hdr : frame.ldr, readback_h);
  BufferHandle counters_h = graph.import_buffer("counters readback", {sizeof(gpu::CloudCounters)});
  add_buffer_readback_pass(graph, frame.counters, counters_h);

  RenderResult result;
  result.width = w;
  result.height = h;
  auto read_back = [&] {
    if (request.output == FrameOutput::Hdr) {
      result.hdr.resize(bytes / 2);
      std::memcpy(result.hdr.data(), readback.mapped(), bytes);
    } else {
      result.ldr.resize(bytes);
      std::memcpy(result.ldr.data(), readback.mapped(), bytes);
    }
    std::memcpy(&result.counters, counters.mapped(), sizeof result.counters);
  };
  auto after_frame = [&](uint32_t f) {
    if (request.on_frame) {
      read_back();
      request.on_frame(f, result);
    }
    if (progress) progress(f + 1, request.frames);
  };
  run(
      std::move(graph), request.frames, request.aliasing, after_frame, staging,
      [&](GpuGraph& gpu) {
        gpu.bind_import(readback_h, readback);
        gpu.bind_import(counters_h, counters);
      },
      &result.plan, profile, warmup);
  read_back();
  return result;
}

void Renderer::save_noise(const fs::path& dir) {
  RenderGraph graph;
  std::vector<std::unique_ptr<Buffer>> staging;
  CloudTextureHandles t = import_textures(graph, scene_defaults(), staging);
  ImageHandle images[3] = {t.base, t.detail, t.noise2d};
  std::vector<std::unique_ptr<Buffer>> downloads;
  std::vector<BufferHandle> handles;
  for (int i = 0; i < 3; ++i) {
    VkDeviceSize bytes = packed_mip_chain_bytes(noise_->images[i].desc());
    downloads.push_back(
        std::make_unique<Buffer>(context_, allocator_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 MemoryUse::HostReadback, noise_->images[i].name() + " download"));
    handles.push_back(graph.import_buffer(downloads.back()->name(), {bytes}));
    add_download_pass(graph, "download " + noise_->images[i].name(), images[i], handles.back());
  }
  run(
      std::move(graph), 1, true, {}, staging,
      [&](GpuGraph& gpu) {
        for (int i = 0; i < 3; ++i) gpu.bind_import(handles[i], *downloads[i]);
      },
      nullptr);
  for (int i = 0; i < 3; ++i) {
    const auto* data = static_cast<const uint8_t*>(downloads[i]->mapped());
    save_noise_file(dir / k_noise_files[i], noise_->images[i].desc(),
                    std::span<const uint8_t>(data, downloads[i]->size()));
  }
}

}  // namespace nimbus
