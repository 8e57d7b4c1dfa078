#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/progress.h"
#include "io/image_writer.h"
#include "io/scene.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"
#include "vk/context.h"

namespace nimbus {

Scene resolve_scene(const std::string& name, const std::vector<std::string>& overrides) {
  Scene scene;
  std::error_code ec;
  if (name.empty())
    scene = default_scene();
  else if (std::filesystem::exists(name, ec) || name.find('/') != std::string::npos ||
           name.ends_with(".json"))
    scene = load_scene(name);
  else
    scene = embedded_scene(name);
  apply_overrides(scene, overrides);
  return scene;
}

namespace {

// "frame_%04d.png": one file per frame. Only a single %d (with optional zero padding and
// width) is allowed, so the name cannot read arbitrary printf arguments.
bool is_sequence_pattern(const std::string& out) {
  auto pos = out.find('%');
  if (pos == std::string::npos) return false;
  size_t i = pos + 1;
  while (i < out.size() && std::isdigit(static_cast<unsigned char>(out[i]))) ++i;
  if (i >= out.size() || out[i] != 'd' || out.find('%', i) != std::string::npos)
    throw InputError("output '" + out + "' may hold one %d (e.g. frame_%04d.png), nothing else");
  return true;
}

std::string frame_path(const std::string& pattern, uint32_t frame) {
  char buf[4096];
  std::snprintf(buf, sizeof buf, pattern.c_str(), frame);
  return buf;
}

}  // namespace

int exit_status(const Context& context) {
  if (uint32_t n = context.validation_message_count()) {
    std::fprintf(stderr, "nimbus: the validation layer reported %u message(s)\n", n);
    return k_exit_validation;
  }
  return k_exit_ok;
}

int run_render(const RenderOptions& options) {
  // Everything the user can get wrong is checked before the GPU is touched.
  ImageFileFormat format;
  Scene scene;
  uint32_t view = 0;
  bool sequence = false;
  try {
    sequence = is_sequence_pattern(options.out);
    format = check_output_path(sequence ? frame_path(options.out, 0) : options.out);
    scene = resolve_scene(options.scene, options.sets);
    const auto& views = debug_view_names();
    view = static_cast<uint32_t>(std::find(views.begin(), views.end(), options.debug_view) -
                                 views.begin());
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }

  Context context({.validation = options.gpu.validation, .device_name = options.gpu.device});
  Renderer renderer(context);
  try {
    if (!options.noise.empty()) renderer.load_noise(options.noise);
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
  RenderRequest request{
      .frame = {.scene = scene,
                .width = options.width,
                .height = options.height,
                .debug_view = view},
      .frames = options.frames,
      .output = format == ImageFileFormat::Exr ? FrameOutput::Hdr : FrameOutput::Ldr,
      .aliasing = !options.no_aliasing};
  auto write = [&](const std::string& path, const RenderResult& r) {
    if (format == ImageFileFormat::Exr)
      write_exr(path, r.width, r.height, r.hdr);
    else
      write_png(path, r.width, r.height, r.ldr);
  };
  if (sequence)
    request.on_frame = [&](uint32_t f, const RenderResult& r) {
      try {
        write(frame_path(options.out, f), r);
      } catch (const IoError& e) {  // a disk failure, not bad input: exit 1 as for one file
        throw std::runtime_error(e.what());
      }
    };
  Progress progress;
  RenderResult result;
  try {
    result = renderer.render(request, std::ref(progress));
  } catch (const IoError& e) {  // a weather image named by the scene
    throw InputError(e.what());
  }
  if (options.print_plan) std::printf("%s", result.plan.c_str());

  if (!sequence) write(options.out, result);
  std::fprintf(stderr, "wrote %s (%ux%u, %u frames, %s)\n", options.out.c_str(), result.width,
               result.height, options.frames, context.device_name().c_str());
  return exit_status(context);
}

int run_bake_noise(const BakeNoiseOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(options.out, ec))
    throw InputError("output folder '" + options.out + "' does not exist");
  Context context({.validation = options.gpu.validation, .device_name = options.gpu.device});
  Renderer renderer(context);
  renderer.save_noise(options.out);
  std::fprintf(stderr, "wrote base.nvol, detail.nvol, noise2d.nvol to %s\n", options.out.c_str());
  return exit_status(context);
}

int run_devices(const GpuOptions& options) {
  Context context({.validation = options.validation, .device_name = options.device});
  for (const std::string& line : context.describe_devices()) std::printf("%s\n", line.c_str());
  std::printf("selected: %s (%s)\n", context.device_name().c_str(), context.driver_info().c_str());
  return k_exit_ok;
}

}  // namespace nimbus
