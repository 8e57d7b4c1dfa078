// Soak: the demo under Xvfb through seeded random resizes, minimises and scene reloads
// (`nimbus demo --soak SEED`, app/soak_script.h), and a long `nimbus render`, with validation on:
// no validation message, no sanitizer report, the events really reached the swapchain and the
// graph, and resident memory flat once warm.
//
// The normal suite runs a short version. NIMBUS_SOAK_FRAMES sets the length (CI's soak step
// runs thousands of frames in the sanitizer build; docs/reliability.md has the numbers).
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "run_command.h"
#include "test_folder.h"

extern char** environ;

namespace {
namespace fs = std::filesystem;

// Growth allowed from the first sample after warm-up to the last: a tenth of the warm
// resident set, at least 8 MiB (malloc's arenas settle by a few MiB either way).
uint64_t allowed_growth_kib(uint64_t warm_kib) {
  return std::max<uint64_t>(warm_kib / 10, 8 * 1024);
}

uint32_t soak_frames(uint32_t short_default) {
  const char* value = std::getenv("NIMBUS_SOAK_FRAMES");
  return value && *value ? uint32_t(std::strtoul(value, nullptr, 10)) : short_default;
}

// The sanitizer build's allocator keeps freed memory in a quarantine (256 MiB by default) that
// would read as growth; a small one keeps use-after-free detection and the samples honest.
const std::string k_asan_quarantine = "ASAN_OPTIONS=quarantine_size_mb=16 ";

// The numbers after `label` on the output line that starts with it.
std::vector<uint64_t> numbers_after(const std::string& output, const std::string& label) {
  std::vector<uint64_t> out;
  const auto at = output.find(label);
  if (at == std::string::npos) return out;
  std::istringstream line(
      output.substr(at + label.size(), output.find('\n', at) - at - label.size()));
  uint64_t n;
  while (line >> n) out.push_back(n);
  return out;
}

// "12 resizes" -> 12, from the soak's summary line.
uint64_t count_of(const std::string& summary, const std::string& what) {
  const auto at = summary.find(" " + what);
  if (at == std::string::npos) return 0;
  auto start = summary.rfind(' ', at - 1);
  return std::strtoull(summary.c_str() + start + 1, nullptr, 10);
}

void expect_no_reports(const std::string& output) {
  for (const char* bad : {"validation", "Sanitizer", "runtime error", "nimbus: "})
    EXPECT_EQ(output.find(bad), std::string::npos) << "'" << bad << "' in:\n" << output;
}

// The soaks run the default frame, temporal pipeline on. It once grew the resident set by ~310
// KiB a frame on lavapipe (Mesa 22.3): the driver compiled the reprojection shader anew at every
// bind, specialised on its uniform buffer, and kept each copy (shaders/reproject.comp says why it
// now reads a storage buffer). The render soak also runs with the pipeline off.
const std::string k_no_temporal = " --set temporal.enabled=false";

void soak_demo(const std::string& settings, uint32_t frames) {
  if (std::system("command -v xvfb-run > /dev/null") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (cmake/install-deps.sh installs it)";
  const auto start = std::chrono::steady_clock::now();
  CommandResult r = run_command_retrying_xvfb(
      k_asan_quarantine + "xvfb-run -a -s '-screen 0 640x480x24' " + NIMBUS_BINARY +
      " demo --validation --width 96 --height 64 " + "--present immediate --soak 7 --frames " +
      std::to_string(frames) + settings);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_no_reports(r.output);
  const auto at = r.output.find("soak: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string summary = r.output.substr(at, r.output.find('\n', at) - at);
  std::printf("%s (%.0f s)\n", summary.c_str(), seconds);

  // The events happened and reached the window, the swapchain and the graph.
  const uint64_t resizes = count_of(summary, "resizes"), minimises = count_of(summary, "minimises"),
                 reloads = count_of(summary, "scene reloads"),
                 swapchains = count_of(summary, "swapchains"),
                 builds = count_of(summary, "graph builds"),
                 skipped = count_of(summary, "minimised frames");
  EXPECT_EQ(count_of(summary, "frames,"), frames) << summary;
  EXPECT_GE(resizes, frames / 100) << summary;
  EXPECT_GE(minimises, std::max<uint64_t>(1, frames / 400)) << "about 1 in 100 frames: " << summary;
  EXPECT_GE(reloads, 1u) << summary;
  EXPECT_EQ(skipped, 3 * minimises) << "each minimise draws nothing for 3 frames: " << summary;
  // A resize to the size the window has already makes no new swapchain, so allow a few.
  EXPECT_GE(swapchains, resizes * 9 / 10) << "resizes must recreate the swapchain: " << summary;
  EXPECT_GE(builds, swapchains) << "every new swapchain rebuilds the graph: " << summary;

  // Every sample is taken in the same state (base size and scene, 30 frames after returning to
  // it), so they compare. Device memory is exactly the same each time.
  const auto resident = numbers_after(r.output, "soak: resident KiB at each cycle's sample:");
  const auto device = numbers_after(r.output, "soak: device memory KiB at each cycle's sample:");
  ASSERT_EQ(resident.size(), (frames + 169) / 200) << r.output;
  ASSERT_EQ(device.size(), resident.size());
  for (uint64_t d : device) EXPECT_EQ(d, device[0]) << "device memory grew: " << r.output;
  const uint64_t max = *std::max_element(resident.begin(), resident.end());
  std::printf(
      "resident memory: first %llu KiB, after warm-up %llu KiB, last %llu KiB, max %llu "
      "KiB over %zu samples\n",
      (unsigned long long)resident.front(),
      (unsigned long long)resident[resident.size() > 1 ? 1 : 0],
      (unsigned long long)resident.back(), (unsigned long long)max, resident.size());
  if (resident.size() >= 3) {  // the first cycle is the warm-up
    // The end is the lowest of the last three samples: the resident set swings by tens of MiB
    // between cycles in the sanitizer build (2000 frames: 426 MiB after warm-up, 487 at most, 463
    // last), while a leak raises all three.
    const uint64_t warm = resident[1];
    const uint64_t last = *std::min_element(
        resident.end() - std::min<size_t>(3, resident.size() - 1), resident.end());
    EXPECT_LE(last, warm + allowed_growth_kib(warm))
        << "resident memory grew from " << warm << " KiB after warm-up to " << last << " KiB";
  }
}

// VmRSS of a running process, in KiB (0 once it is gone).
uint64_t resident_kib_of(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::strtoull(line.c_str() + 6, nullptr, 10);
  return 0;
}

TEST(Soak, DemoThroughRandomResizesMinimisesAndSceneReloads) {
  soak_demo("", soak_frames(240));
}

// The render's resident set after warm-up and at the end, from samples over its whole run.
// Warm: the median of the samples from just after the noise bake's peak (the largest sample of
// the first half; what the bake staged is freed after it), and at least a quarter in, to 60% of
// the run. Last: the median of 80% to 90% (the last tenth is the tear-down, which frees what the
// driver held). Medians, because the sanitizer build's resident set dips and swings by tens of
// MiB for a moment (after the bake: 610 -> 460 -> 490 MiB within a second) while a leak moves
// every sample.
std::pair<uint64_t, uint64_t> warm_and_last(const std::vector<uint64_t>& samples) {
  const size_t n = samples.size();
  const size_t peak = std::max_element(samples.begin(), samples.begin() + n / 2) - samples.begin();
  auto median = [&](size_t from, size_t to) {
    std::vector<uint64_t> part(samples.begin() + from, samples.begin() + std::max(to, from + 1));
    std::nth_element(part.begin(), part.begin() + part.size() / 2, part.end());
    return part[part.size() / 2];
  };
  const size_t warm_from = std::max(n / 4, peak + n / 20);
  return {median(warm_from, n * 6 / 10), median(n * 8 / 10, n * 9 / 10)};
}

void soak_render(const std::string& settings, uint32_t frames) {
  const fs::path dir = fresh_test_folder("soak");
  const fs::path log = dir / "render.log";
  const std::string command = k_asan_quarantine + "exec " + NIMBUS_BINARY +
                              " render --validation --width 64 --height 36 --frames " +
                              std::to_string(frames) + settings + " --out '" +
                              (dir / "last.png").string() + "' > '" + log.string() + "' 2>&1";
  const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  // Sampled every 50 ms; `exec` makes the shell's pid the renderer's.
  std::vector<uint64_t> samples;
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (uint64_t kib = resident_kib_of(pid)) samples.push_back(kib);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream in(log);
  std::stringstream output;
  output << in.rdbuf();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output.str();
  expect_no_reports(output.str());
  ASSERT_GE(samples.size(), 20u) << "the run was too short to sample";
  const auto [warm, last] = warm_and_last(samples);
  const uint64_t max = *std::max_element(samples.begin(), samples.end());
  std::printf(
      "render --frames %u: %.0f s, resident memory first %llu KiB, after warm-up %llu "
      "KiB, last %llu KiB, max %llu KiB (%zu samples)\n",
      frames, seconds, (unsigned long long)samples.front(), (unsigned long long)warm,
      (unsigned long long)last, (unsigned long long)max, samples.size());
  EXPECT_LE(last, warm + allowed_growth_kib(warm))
      << "resident memory grew from " << warm << " KiB after warm-up to " << last << " KiB";
}

// The short run's length. In the sanitizer build, ASan's allocator and the validation layer settle
// over the first ~150 frames (resident memory rose 397 -> 498 MiB there, then stayed within 2%,
// 502 -> 510 MiB, over 2000 frames), so its run is longer: the warm window, at least a quarter
// of the way in, then falls after the rise.
#if defined(__SANITIZE_ADDRESS__)
constexpr uint32_t k_short_render_frames = 800;
#else
constexpr uint32_t k_short_render_frames = 150;
#endif

TEST(Soak, LongRenderKeepsResidentMemoryFlat) {
  soak_render("", soak_frames(k_short_render_frames));
}

TEST(Soak, LongRenderWithoutTheTemporalPipelineKeepsResidentMemoryFlat) {
  soak_render(k_no_temporal, soak_frames(k_short_render_frames));
}

}  // namespace
