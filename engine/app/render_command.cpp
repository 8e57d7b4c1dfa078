#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/output_targets.h"
#include "app/progress.h"
#include "io/cloud_profiles.h"
#include "io/image_writer.h"
#include "io/scene.h"
#include "io/texture_files.h"
#include "renderer/frame_limits.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"
#include "renderer/weather_over_time.h"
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
  check_scene_files(scene);
  return scene;
}

void check_scene_files(const Scene& scene) {
  // Decoded here once to check it (the renderer decodes it again when it builds the frame):
  // a missing or unreadable weather image is bad input, refused before the device exists.
  if (!scene.weather.image.empty()) {
    try {
      load_weather_image(scene.folder / scene.weather.image);
    } catch (const IoError& e) {
      throw InputError(e.what());
    }
  }
  // Likewise a missing or invalid profile table (clouds.profiles).
  if (!scene.clouds.profiles.empty()) {
    try {
      load_profile_table(scene);
    } catch (const SceneError& e) {
      throw InputError(e.what());
    }
  }
  try {
    load_weather_state_images(scene);  // every state's image, and that they share one size
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
}

void check_frame_limits(Renderer& renderer, const RenderRequest& request, const std::string& what,
                        VkDeviceSize extra_host_bytes) {
  try {
    renderer.check_limits(request, extra_host_bytes);
  } catch (const FrameLimitError& e) {
    throw InputError(what + ": " + e.what());
  }
}

void check_output_file(const std::string& path) {
  try {
    check_output_file_path(path);
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
}

std::string size_flags(uint32_t width, uint32_t height) {
  return "--width " + std::to_string(width) + " --height " + std::to_string(height);
}

int exit_status(const Context& context) {
  if (uint32_t n = context.validation_message_count()) {
    std::fprintf(stderr, "nimbus: the validation layer reported %u message(s)\n", n);
    return k_exit_validation;
  }
  return k_exit_ok;
}

namespace {

// What a sequence had written when frame `failed` could not be: for the runtime error.
std::string written_so_far(const OutputTargets& targets, uint32_t failed) {
  if (failed == 0) return "no frame was written";
  return "frames 0 to " + std::to_string(failed - 1) + " were written (" + targets.paths.front() +
         " to " + targets.paths[failed - 1] + ")";
}

}  // namespace

int run_render(const RenderOptions& options) {
  // Everything the user can get wrong is checked before the device is created: every output
  // file, the scene and the files it names, the noise folder.
  OutputTargets targets;
  Scene scene;
  NoiseFiles noise;
  uint32_t view = 0;
  try {
    targets = check_output_targets(options.out, options.frames);
    scene = resolve_scene(options.scene, options.sets);
    if (!options.noise.empty()) noise = load_noise_files(options.noise);
    const auto& views = debug_view_names();
    view = static_cast<uint32_t>(std::find(views.begin(), views.end(), options.debug_view) -
                                 views.begin());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  const ImageFileFormat format = targets.format;

  Context context({.validation = options.gpu.validation, .device_name = options.gpu.device});
  Renderer renderer(context);
  if (!noise.volumes.empty()) renderer.use_noise(std::move(noise));
  RenderRequest request{
      .frame = {.scene = scene,
                .width = options.width,
                .height = options.height,
                .debug_view = view},
      .frames = options.frames,
      .output = format == ImageFileFormat::Exr ? FrameOutput::Hdr : FrameOutput::Ldr,
      .aliasing = !options.no_aliasing};
  check_frame_limits(renderer, request, size_flags(options.width, options.height));
  auto write = [&](const std::string& path, const RenderResult& r) {
    if (format == ImageFileFormat::Exr)
      write_exr(path, r.width, r.height, r.hdr);
    else
      write_png(path, r.width, r.height, r.ldr);
  };
  // A frame of a sequence that cannot be written is a runtime failure (exit 1, like a single
  // file's): every target was checked, so the disk or the folder changed meanwhile.
  if (targets.sequence)
    request.on_frame = [&](uint32_t f, const RenderResult& r) {
      try {
        write(targets.paths[f], r);
      } catch (const std::exception& e) {
        throw std::runtime_error(std::string(e.what()) + "; " + written_so_far(targets, f));
      }
    };
  Progress progress;
  RenderResult result = renderer.render(request, std::ref(progress));
  if (options.print_plan) std::printf("%s", result.plan.c_str());

  if (!targets.sequence) write(options.out, result);
  std::fprintf(stderr, "wrote %s (%ux%u, %u frames, %s)\n", options.out.c_str(), result.width,
               result.height, options.frames, context.device_name().c_str());
  return exit_status(context);
}

int run_bake_noise(const BakeNoiseOptions& options) {
  try {
    check_output_folder(options.out);
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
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
