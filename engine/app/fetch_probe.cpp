#include "app/fetch_probe.h"

#include <algorithm>
#include <cmath>

#include "passes/fetch_probe_pass.h"
#include "passes/noise_bake_pass.h"
#include "timing/capture_files.h"
#include "vk/image_desc.h"

namespace nimbus {
namespace {

// 256 x 256 invocations x 64 fetches: 4.2 M fetches, tens of milliseconds on lavapipe; a GPU
// needs up to 64 times more rows to take k_min_probe_ms.
constexpr uint32_t k_probe_width = 256, k_probe_rows = 256, k_max_rows = 256 * 64;
constexpr double k_min_probe_ms = 5.0;

const char* const k_coherent = "fetch probe (coherent)";
const char* const k_cached = "fetch probe (coherent, level 2)";
const char* const k_random = "fetch probe (random)";
const char* const k_plane = "fetch probe (2D)";

// "128x128x128 rgba8, linear filtering, repeat": what a probe sampled, for bench.md.
std::string described(const ImageDesc& d) {
  return std::to_string(d.width) + "x" + std::to_string(d.height) +
         (d.is_3d() ? "x" + std::to_string(d.depth) : std::string()) + " " + format_name(d.format) +
         ", linear filtering, repeat";
}

}  // namespace

FetchProbeResult measure_fetch_rate(Renderer& renderer, uint32_t frames, uint32_t warmup) {
  warmup = std::max(warmup, 1u);
  frames = std::max(frames, 1u);
  FetchProbeResult result;
  uint32_t rows = k_probe_rows;
  for (;;) {
    RenderGraph graph;
    CloudTextureHandles textures;
    add_noise_bake_passes(graph, textures);
    const ImageDesc volume = graph.resource(textures.base.index).image;
    add_fetch_probe_pass(graph, k_coherent, textures.base,
                         fetch_probe_params(k_probe_width, rows, false, volume.width));
    add_fetch_probe_pass(graph, k_cached, textures.base,
                         fetch_probe_params(k_probe_width, rows, false, volume.width, 2.0f));
    add_fetch_probe_pass(graph, k_random, textures.base,
                         fetch_probe_params(k_probe_width, rows, true, volume.width));
    const ImageDesc plane = graph.resource(textures.noise2d.index).image;
    add_fetch_probe_pass(graph, k_plane, textures.noise2d,
                         fetch_probe_2d_params(k_probe_width, rows, plane.width));
    FrameRunner& runner = renderer.runner();
    runner.build(std::move(graph), renderer.host_buffers(), {.timing = true});
    ProfileResult timings;
    for (uint32_t f = 0; f < warmup + frames; ++f) {
      runner.run_frame();
      for (FrameTiming& t : runner.collect_timings())
        if (t.frame >= warmup) timings.frames.push_back(std::move(t));
    }
    runner.reset();

    const uint64_t fetches = uint64_t(k_probe_width) * rows * k_fetch_probe_fetches;
    result.coherent = {fetches, pass_median_ms(timings, {k_coherent})};
    result.cached = {fetches, pass_median_ms(timings, {k_cached})};
    result.random = {fetches, pass_median_ms(timings, {k_random})};
    result.plane = {fetches, pass_median_ms(timings, {k_plane})};
    result.volume = described(volume);
    result.plane_texture = described(plane);
    const double shortest =
        std::min({result.coherent.ms, result.cached.ms, result.random.ms, result.plane.ms});
    if (shortest >= k_min_probe_ms || rows >= k_max_rows) break;
    // Grow by a power of two to reach the minimum time, at least doubling.
    uint32_t grow = 2;
    while (grow < 64 && shortest * grow < k_min_probe_ms) grow *= 2;
    rows = std::min(k_max_rows, rows * grow);
  }
  return result;
}

}  // namespace nimbus
