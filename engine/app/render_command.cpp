#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "io/image_writer.h"
#include "io/scene.h"
#include "renderer/renderer.h"
#include "vk/context.h"

namespace nimbus {

namespace {

// "frame 3/8, 1.2 s elapsed, ~2.0 s left" on one terminal line; nothing when stderr is no tty.
class Progress {
 public:
  explicit Progress(uint32_t total) : total_(total), tty_(::isatty(STDERR_FILENO)) {}
  void operator()(uint32_t done, uint32_t) {
    if (!tty_ || total_ < 2) return;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double left = elapsed / done * (total_ - done);
    std::fprintf(stderr, "\rframe %u/%u, %.1f s elapsed, ~%.1f s left   ", done, total_, elapsed,
                 left);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  uint32_t total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// A scene file, or the name of a shipped scene.
Scene resolve_scene(const std::string& name) {
  if (name.empty()) return default_scene();
  std::error_code ec;
  if (std::filesystem::exists(name, ec) || name.find('/') != std::string::npos ||
      name.ends_with(".json"))
    return load_scene(name);
  return embedded_scene(name);
}

int exit_status(const Context& context) {
  if (uint32_t n = context.validation_message_count()) {
    std::fprintf(stderr, "nimbus: the validation layer reported %u message(s)\n", n);
    return k_exit_validation;
  }
  return k_exit_ok;
}

}  // namespace

const std::vector<std::string>& debug_view_names() {
  static const std::vector<std::string> names = {"none",    "base-noise",   "detail-noise",
                                                 "weather", "density",      "transmittance",
                                                 "steps",   "light-density"};
  return names;
}

int run_render(const RenderOptions& options) {
  // Everything the user can get wrong is checked before the GPU is touched.
  ImageFileFormat format;
  Scene scene;
  uint32_t view = 0;
  try {
    format = check_output_path(options.out);
    scene = resolve_scene(options.scene);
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
  Progress progress(options.frames);
  RenderResult result;
  try {
    result = renderer.render(request, std::ref(progress));
  } catch (const IoError& e) {  // a weather image named by the scene
    throw InputError(e.what());
  }
  if (options.print_plan) std::printf("%s", result.plan.c_str());

  if (format == ImageFileFormat::Exr)
    write_exr(options.out, result.width, result.height, result.hdr);
  else
    write_png(options.out, result.width, result.height, result.ldr);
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
