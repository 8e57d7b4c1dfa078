// nimbus reference: the path-traced reference of a scene (renderer/reference.h), written as a
// float EXR with its sample count (io/reference_exr.h); --resume adds samples to such a file.
// Every input is checked before the device is created: flags, scene, output, the resumed file
// and whether it is a reference of the same scene, size and bounce limit.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "app/commands.h"
#include "io/image_reader.h"
#include "io/image_writer.h"
#include "io/reference_exr.h"
#include "io/texture_files.h"
#include "renderer/frame_limits.h"
#include "renderer/phase_integral.h"
#include "renderer/reference.h"
#include "renderer/renderer.h"
#include "timing/image_metrics.h"
#include "vk/context.h"

namespace nimbus {
namespace {

// What a reference file's samples are of: resuming adds samples only to the same thing.
std::string fingerprint(const Scene& scene, const ReferenceOptions& o) {
  std::string text = std::to_string(o.width) + "x" + std::to_string(o.height) + " max-bounces " +
                     std::to_string(o.max_bounces);
  if (o.furnace > 0) text += " furnace " + std::to_string(o.furnace);
  if (o.no_sky_light) text += " no-sky-light";
  return text + " scene " + scene_to_json(scene);
}

// "samples 48 of 256 (1.9 samples/s), 25.3 s elapsed, ~109 s left" on one terminal line.
class SampleProgress {
 public:
  void operator()(uint32_t done, uint32_t total) {
    if (!tty_) return;
    const double elapsed = seconds();
    const double rate = done / std::max(elapsed, 1e-9);
    std::fprintf(stderr, "\rsamples %u of %u (%.2f samples/s), %.1f s elapsed, ~%.0f s left   ",
                 done, total, rate, elapsed, (total - done) / std::max(rate, 1e-9));
    if (done == total) std::fprintf(stderr, "\n");
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool tty_ = ::isatty(STDERR_FILENO);
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

int run_reference(const ReferenceOptions& options) {
  Scene scene;
  NoiseFiles noise;
  ReferenceImage resumed;
  try {
    if (check_output_path(options.out) != ImageFileFormat::Exr)
      throw InputError("--out: '" + options.out +
                       "' must be an .exr (the reference is linear float)");
    if (!options.png.empty() && check_output_path(options.png) != ImageFileFormat::Png)
      throw InputError("--png: '" + options.png + "' must be a .png");
    scene = resolve_scene(options.scene, options.sets);
    if (!options.noise.empty()) noise = load_noise_files(options.noise);
    if (!options.resume.empty()) {
      resumed = read_reference_exr(options.resume);
      if (resumed.width != options.width || resumed.height != options.height)
        throw InputError("--resume: '" + options.resume + "' is " + std::to_string(resumed.width) +
                         "x" + std::to_string(resumed.height) + ", not " +
                         std::to_string(options.width) + "x" + std::to_string(options.height));
      if (resumed.fingerprint != fingerprint(scene, options))
        throw InputError("--resume: '" + options.resume +
                         "' is a reference of another scene or bounce limit");
      if (uint64_t(resumed.spp) + options.spp > k_max_reference_spp)
        throw InputError("--resume: '" + options.resume + "' holds " + std::to_string(resumed.spp) +
                         " samples; with --spp " + std::to_string(options.spp) +
                         " that is more than " + std::to_string(k_max_reference_spp));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }

  Context context({.validation = options.gpu.validation, .device_name = options.gpu.device});
  Renderer renderer(context);
  if (!noise.volumes.empty()) renderer.use_noise(std::move(noise));
  ReferenceRequest request{.scene = scene, .width = options.width, .height = options.height};
  request.samples.spp = options.spp;
  request.samples.per_dispatch = reference_samples_per_dispatch(options.width, options.height);
  request.samples.first_sample = resumed.spp;
  request.samples.max_bounces = options.max_bounces;
  request.samples.sky_light = !options.no_sky_light;
  request.samples.phase_scale = cloud_phase_scale(scene);
  if (options.furnace > 0) request.samples.environment = glm::vec4(glm::vec3(options.furnace), 1);
  try {
    check_reference_limits(renderer, request);
  } catch (const FrameLimitError& e) {
    throw InputError(size_flags(options.width, options.height) + ": " + e.what());
  }

  SampleProgress progress;
  ReferenceResult result = render_reference(renderer, request, std::ref(progress));
  const double seconds = progress.seconds();
  ReferenceImage out{result.width, result.height, std::move(result.rgba), result.spp,
                     fingerprint(scene, options)};
  if (resumed.spp > 0) {
    // The mean over all samples: both means weighted by their counts.
    const double total = double(resumed.spp) + options.spp;
    for (size_t i = 0; i < out.rgba.size(); ++i)
      out.rgba[i] = float(
          (double(resumed.rgba[i]) * resumed.spp + double(out.rgba[i]) * options.spp) / total);
    out.spp = resumed.spp + options.spp;
  }
  write_reference_exr(options.out, out);
  if (!options.png.empty()) {
    // Through the tonemap pass's curve at the scene's exposure, as `nimbus render` shows it.
    RgbImage linear{out.width, out.height, {}, ImageFileFormat::Exr};
    for (size_t p = 0; p < size_t(out.width) * out.height; ++p)
      for (int c = 0; c < 3; ++c) linear.rgb.push_back(out.rgba[4 * p + c]);
    const std::vector<float> shown =
        to_compare_space(linear, CompareSpace::Display, scene.tonemap.exposure);
    std::vector<uint8_t> rgba(size_t(out.width) * out.height * 4, 255);
    for (size_t p = 0; p < size_t(out.width) * out.height; ++p)
      for (int c = 0; c < 3; ++c)
        rgba[4 * p + c] =
            static_cast<uint8_t>(std::lround(std::clamp(shown[3 * p + c], 0.0f, 1.0f) * 255));
    write_png(options.png, out.width, out.height, rgba);
  }
  std::fprintf(stderr, "wrote %s (%ux%u, %u samples a pixel, %u new in %.1f s, %s)\n",
               options.out.c_str(), out.width, out.height, out.spp, options.spp, seconds,
               context.device_name().c_str());
  return exit_status(context);
}

}  // namespace nimbus
