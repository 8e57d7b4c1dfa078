// nimbus profile: per-pass GPU timing of a scene, as a table, CSV and a Chrome trace.
#include <cstdio>

#include "app/commands.h"
#include "app/progress.h"
#include "io/image_writer.h"
#include "renderer/renderer.h"
#include "timing/capture_files.h"
#include "vk/context.h"

namespace nimbus {

int run_profile(const ProfileOptions& options) {
  Scene scene;
  try {
    scene = resolve_scene(options.scene, options.sets);
    for (const std::string& path : {options.csv, options.trace})
      if (!path.empty()) check_output_file(path);
  } catch (const SceneError& e) {
    throw InputError(e.what());
  }
  Context context({.validation = options.gpu.validation, .device_name = options.gpu.device});
  Renderer renderer(context);
  const RenderRequest request{
      .frame = {.scene = scene, .width = options.width, .height = options.height},
      .frames = options.frames};
  check_frame_limits(renderer, request, size_flags(options.width, options.height));
  Progress progress;
  ProfileResult result = renderer.profile(request, options.warmup, std::ref(progress));
  const std::string settings =
      "scene " + (options.scene.empty() ? "cumulus" : options.scene) + ", " +
      std::to_string(options.width) + "x" + std::to_string(options.height) + ", temporal " +
      (scene.temporal.enabled ? "on" : "off") + ", " + std::to_string(options.frames) +
      " frames after " + std::to_string(options.warmup) + " warm-up";
  std::printf("%s, %s\n%s\n", result.device.c_str(), result.driver.c_str(), settings.c_str());
  std::printf("%s", pass_table(result).c_str());
  const gpu::CloudCounters& c = result.counters;
  std::printf(
      "cloud pass work, last frame: %u rays, %u steps, %u density + %u cheap + %u light samples, "
      "%u light-volume reads, %u loop passes (%.0f%% of the subgroups' lanes busy)\n",
      c.rays, c.steps, c.density_samples, c.cheap_samples, c.light_samples, c.volume_samples,
      c.passes, c.subgroup_passes ? 100.0 * c.passes / c.subgroup_passes : 0.0);
  if (!options.csv.empty()) write_timing_csv(options.csv, result);
  if (!options.trace.empty()) write_chrome_trace(options.trace, result, settings);
  return exit_status(context);
}

}  // namespace nimbus
