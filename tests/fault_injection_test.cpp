// The error paths, driven by NIMBUS_FAULT (vk/fault_injection.h): for every command that writes
// files, an allocation that fails (the first, one in the middle, the last), a GPU that is lost
// (the first submission, a later one, the last) and a disk that fills up must each end in exit
// 1 with one clear line naming what failed: no crash, no validation message (a Vulkan object
// left behind is one, at vkDestroyDevice), no sanitizer report, and nothing half-written or
// temporary left in the output folder, whose earlier files stay as they were.
//
// The Ns come from a run with NIMBUS_FAULT=count, so the cases follow the frame as it changes.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "run_command.h"
#include "test_folder.h"

namespace {
namespace fs = std::filesystem;

// A fresh output folder per test, so the tests can run in parallel.
fs::path fresh_dir() {
  return fresh_test_folder("fault_injection");
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// How many allocations, submits and writes `args` makes (NIMBUS_FAULT=count).
struct SiteCounts {
  uint64_t allocations = 0, submits = 0, writes = 0;
};

// `nimbus ARGS` as a shell command line.
std::string nimbus(const std::string& args) {
  return std::string(NIMBUS_BINARY) + " " + args;
}

// The same under a virtual X server, for the demo.
std::string nimbus_in_xvfb(const std::string& args) {
  return "xvfb-run -a -s '-screen 0 640x480x24' " + nimbus(args);
}

SiteCounts count_sites(const std::string& command) {
  CommandResult r = run_command_retrying_xvfb("NIMBUS_FAULT=count " + command);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  SiteCounts c;
  const auto at = r.output.find("nimbus: fault sites: ");
  EXPECT_NE(at, std::string::npos) << r.output;
  if (at == std::string::npos) return c;
  unsigned long long a = 0, s = 0, w = 0;
  EXPECT_EQ(std::sscanf(r.output.c_str() + at,
                        "nimbus: fault sites: %llu allocations, %llu "
                        "submits, %llu writes",
                        &a, &s, &w),
            3)
      << r.output;
  c = {a, s, w};
  std::printf("%s: %llu allocations, %llu submits, %llu writes\n", command.c_str(), a, s, w);
  return c;
}

// First, middle and last of 1..n, without repeats.
std::vector<uint64_t> first_middle_last(uint64_t n) {
  std::set<uint64_t> picks{1, (n + 1) / 2, n};
  picks.erase(0);
  return {picks.begin(), picks.end()};
}

std::map<std::string, std::string> folder_contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    files[fs::relative(entry.path(), dir).string()] = bytes.str();
  }
  return files;
}

// Runs `args` with NIMBUS_FAULT=`fault` and checks the failure was clean: exit 1, exactly one
// "nimbus: " line and it contains `message`, no validation or sanitizer report, no temporary
// file, the files that were there before untouched. Returns the folder's files afterwards.
std::map<std::string, std::string> expect_clean_failure(const std::string& fault,
                                                        const std::string& command,
                                                        const std::string& message,
                                                        const fs::path& dir) {
  const auto before = folder_contents(dir);
  CommandResult r = run_command_retrying_xvfb("NIMBUS_FAULT=" + fault + " " + command);
  const std::string where = "NIMBUS_FAULT=" + fault + " " + command + "\n" + r.output;
  EXPECT_EQ(r.exit_code, 1) << where;
  std::istringstream lines(r.output);
  std::string line;
  int nimbus_lines = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("nimbus: ", 0) == 0) {
      ++nimbus_lines;
      EXPECT_NE(line.find(message), std::string::npos) << where;
    }
    for (const char* bad : {"validation", "Sanitizer", "runtime error", "terminate called",
                            "Assertion", "Segmentation"})
      EXPECT_EQ(line.find(bad), std::string::npos) << "'" << bad << "' in: " << where;
  }
  EXPECT_EQ(nimbus_lines, 1) << where;
  const auto after = folder_contents(dir);
  for (const auto& [name, bytes] : after)
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name << " left behind: " << where;
  for (const auto& [name, bytes] : before) {
    auto it = after.find(name);
    EXPECT_TRUE(it != after.end()) << name << " was removed: " << where;
    if (it != after.end()) {
      EXPECT_EQ(it->second, bytes) << name << " was changed: " << where;
    }
  }
  return after;
}

// A file that was there before the run, which a failed run must leave alone.
void write_earlier_file(const fs::path& path) {
  std::ofstream(path, std::ios::binary) << "an earlier run's output";
}

bool is_complete_png(const std::string& bytes) {
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load_from_memory(
      reinterpret_cast<const unsigned char*>(bytes.data()), int(bytes.size()), &w, &h, &n, 4);
  stbi_image_free(pixels);
  return pixels != nullptr;
}

const std::string k_small = " --width 48 --height 27";
const std::string k_out_of_memory = "out of device memory while allocating ";
const std::string k_device_lost = "the GPU was lost (VK_ERROR_DEVICE_LOST) during ";
const std::string k_disk_full = ": No space left on device";

// Noise volumes baked once per test into a folder of its own, so each render case takes a
// second rather than the bake's five; bake-noise's own test covers the bake.
std::string baked_noise(const fs::path& dir) {
  const fs::path noise = dir / "noise";
  fs::create_directories(noise);
  CommandResult r = run_nimbus("bake-noise --out " + quoted(noise));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return " --noise " + quoted(noise);
}

// render --out x.png and x.exr: each allocation case, the first and the last submission, the
// write. The earlier file of the same name stays.
void check_render_single(const std::string& extension) {
  const fs::path dir = fresh_dir();
  const fs::path out = dir / ("out" + extension);
  const std::string args =
      "render" + k_small + " --frames 3" + baked_noise(dir) + " --out " + quoted(out);
  const SiteCounts counts = count_sites(nimbus(args));
  ASSERT_GE(counts.allocations, 3u);
  ASSERT_EQ(counts.submits, 3u) << "one submission per frame";
  ASSERT_EQ(counts.writes, 1u);
  fs::remove(out);
  write_earlier_file(out);
  for (uint64_t n : first_middle_last(counts.allocations))
    expect_clean_failure("alloc:" + std::to_string(n), nimbus(args), k_out_of_memory, dir);
  expect_clean_failure("device-lost:1", nimbus(args), k_device_lost + "frame 0", dir);
  expect_clean_failure("device-lost:3", nimbus(args), k_device_lost + "frame 2", dir);
  expect_clean_failure("write:1", nimbus(args), "cannot write " + out.string() + k_disk_full, dir);
}

TEST(FaultInjection, RenderPngFailsCleanlyOnEachFault) {
  check_render_single(".png");
}

TEST(FaultInjection, RenderExrFailsCleanlyOnEachFault) {
  check_render_single(".exr");
}

// A %d sequence: a fault during frame k leaves frames 0 to k-1, each complete, and the earlier
// file of frame k untouched; a full disk on frame 1 is exit 1 like a single file's.
TEST(FaultInjection, RenderSequenceKeepsOnlyCompleteFrames) {
  const fs::path root = fresh_dir(), dir = root / "frames";
  fs::create_directories(dir);
  const std::string args = "render" + k_small + " --frames 3" + baked_noise(root) + " --out " +
                           quoted(dir / "frame_%04d.png");
  const SiteCounts counts = count_sites(nimbus(args));
  ASSERT_EQ(counts.submits, 3u);
  ASSERT_EQ(counts.writes, 3u);
  for (const auto& entry : fs::directory_iterator(dir)) fs::remove(entry.path());
  write_earlier_file(dir / "frame_0001.png");

  auto files = expect_clean_failure("device-lost:2", nimbus(args), k_device_lost + "frame 1", dir);
  ASSERT_TRUE(files.count("frame_0000.png"));
  EXPECT_TRUE(is_complete_png(files["frame_0000.png"]));
  EXPECT_FALSE(files.count("frame_0002.png"));

  fs::remove(dir / "frame_0000.png");
  files =
      expect_clean_failure("write:2", nimbus(args),
                           "cannot write " + (dir / "frame_0001.png").string() + k_disk_full, dir);
  ASSERT_TRUE(files.count("frame_0000.png"));
  EXPECT_TRUE(is_complete_png(files["frame_0000.png"]));
  EXPECT_FALSE(files.count("frame_0002.png"));

  fs::remove(dir / "frame_0000.png");
  files = expect_clean_failure("alloc:" + std::to_string(counts.allocations), nimbus(args),
                               k_out_of_memory, dir);
  EXPECT_EQ(files.size(), 1u) << "only the earlier frame_0001.png";
}

// bake-noise writes three volumes: a full disk on the second leaves the first complete and no
// temporary; an allocation or the GPU failing leaves nothing.
TEST(FaultInjection, BakeNoiseFailsCleanlyOnEachFault) {
  const fs::path dir = fresh_dir();
  const std::string args = "bake-noise --out " + quoted(dir);
  const SiteCounts counts = count_sites(nimbus(args));
  ASSERT_EQ(counts.writes, 3u);
  ASSERT_GE(counts.submits, 1u);
  for (const auto& entry : fs::directory_iterator(dir)) fs::remove(entry.path());
  write_earlier_file(dir / "base.nvol");
  for (uint64_t n : first_middle_last(counts.allocations))
    expect_clean_failure("alloc:" + std::to_string(n), nimbus(args), k_out_of_memory, dir);
  expect_clean_failure("device-lost:1", nimbus(args), k_device_lost, dir);
  auto files = expect_clean_failure("write:1", nimbus(args), k_disk_full, dir);
  EXPECT_EQ(files.size(), 1u) << "only the earlier base.nvol";
}

// profile --csv --trace: the files are written after the measurement, so a fault before them
// leaves neither; a full disk on the trace leaves the complete CSV and no temporary.
TEST(FaultInjection, ProfileFailsCleanlyOnEachFault) {
  const fs::path dir = fresh_dir();
  const std::string args = "profile" + k_small + " --frames 3 --warmup 1 --csv " +
                           quoted(dir / "p.csv") + " --trace " + quoted(dir / "p.json");
  const SiteCounts counts = count_sites(nimbus(args));
  ASSERT_EQ(counts.writes, 2u);
  ASSERT_EQ(counts.submits, 4u);
  for (const auto& entry : fs::directory_iterator(dir)) fs::remove(entry.path());
  write_earlier_file(dir / "p.csv");
  for (uint64_t n : first_middle_last(counts.allocations))
    expect_clean_failure("alloc:" + std::to_string(n), nimbus(args), k_out_of_memory, dir);
  expect_clean_failure("device-lost:1", nimbus(args), k_device_lost + "frame 0", dir);
  expect_clean_failure("device-lost:3", nimbus(args), k_device_lost + "frame 2", dir);
  expect_clean_failure("write:1", nimbus(args),
                       "cannot write " + (dir / "p.csv").string() + k_disk_full, dir);
  fs::remove(dir / "p.csv");
  auto files = expect_clean_failure("write:2", nimbus(args),
                                    "cannot write " + (dir / "p.json").string() + k_disk_full, dir);
  EXPECT_TRUE(files.count("p.csv"));
  EXPECT_FALSE(files.count("p.json"));
}

// bench --out-dir, at the smallest matrix: a fault in the middle of the measurements leaves no
// file at all, a full disk on the first file leaves none either.
TEST(FaultInjection, BenchFailsCleanlyOnEachFault) {
  const fs::path dir = fresh_dir();
  const std::string args =
      "bench --width 32 --height 18 --frames 1 --warmup 0 --resolutions "
      "32x18 --out-dir " +
      quoted(dir);
  const SiteCounts counts = count_sites(nimbus(args));
  ASSERT_GE(counts.writes, 3u) << "bench.md, bench.csv, speedups.svg at least";
  for (const auto& entry : fs::directory_iterator(dir)) fs::remove(entry.path());
  write_earlier_file(dir / "bench.md");
  expect_clean_failure("alloc:" + std::to_string((counts.allocations + 1) / 2), nimbus(args),
                       k_out_of_memory, dir);
  expect_clean_failure("alloc:" + std::to_string(counts.allocations), nimbus(args), k_out_of_memory,
                       dir);
  expect_clean_failure("device-lost:" + std::to_string((counts.submits + 1) / 2), nimbus(args),
                       k_device_lost, dir);
  auto files = expect_clean_failure("write:1", nimbus(args), k_disk_full, dir);
  EXPECT_EQ(files.size(), 1u) << "only the earlier bench.md";
}

// The demo under Xvfb: the first submission is the UI's font upload, then the frames; an
// allocation fails in the middle of the start-up and at the first graph's last one.
TEST(FaultInjection, DemoFailsCleanlyOnEachFault) {
  if (std::system("command -v xvfb-run > /dev/null") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (cmake/install-deps.sh installs it)";
  const fs::path dir = fresh_dir();
  const std::string command = nimbus_in_xvfb(
      "demo --width 64 --height 64 --frames 3 --screenshot " + quoted(dir / "shot.png"));
  const SiteCounts counts = count_sites(command);
  ASSERT_EQ(counts.submits, 4u) << "the font upload, then one per frame";
  ASSERT_EQ(counts.writes, 1u);
  fs::remove(dir / "shot.png");
  write_earlier_file(dir / "shot.png");
  expect_clean_failure("device-lost:1", command, k_device_lost + "the UI's font upload", dir);
  expect_clean_failure("device-lost:4", command, k_device_lost + "frame 2", dir);
  for (uint64_t n : first_middle_last(counts.allocations))
    expect_clean_failure("alloc:" + std::to_string(n), command, k_out_of_memory, dir);
  expect_clean_failure("write:1", command,
                       "cannot write " + (dir / "shot.png").string() + k_disk_full, dir);
}

// A malformed NIMBUS_FAULT is bad input: exit 2 naming the variable, before any GPU work (so no
// output file either).
TEST(FaultInjection, MalformedValueIsRefusedUpFront) {
  const fs::path dir = fresh_dir();
  for (const char* value : {"", "alloc", "alloc:", "alloc:0", "alloc:-1", "alloc:1x", "alloc:01",
                            "alloc:99999999999", "boom:3", "ALLOC:1", "count:1", " alloc:1"}) {
    CommandResult r =
        run_command("NIMBUS_FAULT='" + std::string(value) + "' " +
                    nimbus("render" + k_small + " --frames 1 --out " + quoted(dir / "x.png")));
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find("nimbus: NIMBUS_FAULT='" + std::string(value) + "' is not"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "x.png")) << value;
  }
}

}  // namespace
