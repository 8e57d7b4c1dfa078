// What `nimbus` refuses before any GPU work: a size the device cannot render (exit 2 in
// seconds, one line naming the limit, no file), and every input and output check before the
// device is even created. The second part proves the order: with NIMBUS_DEVICE naming no device,
// creating one fails (exit 1), so an exit 2 with the input's message shows the check came first.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "run_command.h"
#include "test_folder.h"

namespace {
namespace fs = std::filesystem;

fs::path out_dir() {
  return fresh_test_folder("up_front");
}

size_t line_count(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

bool empty_folder(const fs::path& dir) {
  return fs::directory_iterator(dir) == fs::directory_iterator();
}

struct Timed {
  CommandResult result;
  double seconds;
};

Timed timed_nimbus(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  CommandResult r = run_nimbus(args);
  return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// 16384 x 16384 is within the flags' range; its frame needs far more memory than lavapipe's
// 2 GiB heap (and used to crash inside the driver after a minute). Refused at once.
TEST(FrameLimitsCli, TheLargestSizeIsRefusedInSecondsNamingTheLimit) {
  const fs::path dir = out_dir();
  Timed t = timed_nimbus("render --width 16384 --height 16384 --frames 1 --out " +
                         (dir / "never.png").string());
  EXPECT_EQ(t.result.exit_code, 2) << t.result.output;
  EXPECT_EQ(line_count(t.result.output), 1u) << t.result.output;
  EXPECT_EQ(t.result.output.rfind("nimbus: --width 16384 --height 16384: the frame needs ", 0), 0u)
      << t.result.output;
  EXPECT_NE(t.result.output.find("the device's largest heap has"), std::string::npos)
      << t.result.output;
  EXPECT_LT(t.seconds, 30.0) << "refused after GPU work";
  EXPECT_TRUE(empty_folder(dir));
  std::printf("refused in %.1f s: %s", t.seconds, t.result.output.c_str());
}

TEST(FrameLimitsCli, ProfileBenchAndEveryBenchResolutionAreCheckedToo) {
  const fs::path dir = out_dir();
  Timed profile = timed_nimbus("profile --width 16384 --height 8192 --frames 1 --warmup 0 --csv " +
                               (dir / "never.csv").string());
  EXPECT_EQ(profile.result.exit_code, 2) << profile.result.output;
  EXPECT_NE(profile.result.output.find("--width 16384 --height 8192: the frame needs"),
            std::string::npos)
      << profile.result.output;
  // The per-pass table's resolutions run after the whole matrix: checked before the first cell.
  Timed bench = timed_nimbus(
      "bench --width 16 --height 16 --frames 1 --warmup 0 --rounds 1 "
      "--resolutions 16x16,16384x16384 --out-dir " +
      dir.string());
  EXPECT_EQ(bench.result.exit_code, 2) << bench.result.output;
  EXPECT_NE(bench.result.output.find("--resolutions 16384x16384: the frame needs"),
            std::string::npos)
      << bench.result.output;
  EXPECT_LT(profile.seconds + bench.seconds, 60.0);
  EXPECT_TRUE(empty_folder(dir));
}

struct EarlyCase {
  std::string name;
  std::string args;     // OUT: a file in the test's folder, FOLDER: that folder, SCENE: a
                        // scene naming a missing weather image
  std::string message;  // part of the one line
};

class ChecksBeforeTheDevice : public ::testing::TestWithParam<EarlyCase> {};

TEST_P(ChecksBeforeTheDevice, RefusalArrivesWithoutADevice) {
  const fs::path dir = out_dir();
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({"weather": {"image": "no-such-map.png"}})";
  std::string args = GetParam().args;
  for (auto [from, to] : {std::pair<std::string, std::string>{"SCENE", scene.string()},
                          {"OUT", (dir / "never").string()},
                          {"FOLDER", dir.string()}})
    if (auto pos = args.find(from); pos != std::string::npos) args.replace(pos, from.size(), to);
  CommandResult r =
      run_command("NIMBUS_DEVICE=no-such-device " + std::string(NIMBUS_BINARY) + " " + args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("no-such-device"), std::string::npos) << "the device came first";
  fs::remove(scene);
  EXPECT_TRUE(empty_folder(dir));
}

// /proc is a folder no one can create files in, root included (the tests may run as root, to
// whom permission bits mean nothing).
INSTANTIATE_TEST_SUITE_P(
    Cases, ChecksBeforeTheDevice,
    ::testing::Values(
        EarlyCase{"render_unwritable_folder", "render --out /proc/x.png",
                  "output folder '/proc' is not writable"},
        EarlyCase{"render_missing_weather_image", "render --scene SCENE --out OUT.png",
                  "cannot open weather image"},
        EarlyCase{"render_missing_noise", "render --noise /nonexistent-noise --out OUT.png",
                  "cannot open noise file '/nonexistent-noise/base.nvol'"},
        EarlyCase{"render_sequence_unwritable", "render --frames 2 --out /proc/f_%d.png",
                  "output folder '/proc' is not writable"},
        EarlyCase{"bake_noise_unwritable_folder", "bake-noise --out /proc",
                  "output folder '/proc' is not writable"},
        EarlyCase{"profile_unwritable_csv", "profile --csv /proc/x.csv",
                  "output folder '/proc' is not writable"},
        EarlyCase{"profile_trace_is_a_folder", "profile --trace FOLDER", "' is a folder"},
        EarlyCase{"profile_missing_weather_image", "profile --scene SCENE",
                  "cannot open weather image"},
        EarlyCase{"bench_unwritable_folder", "bench --out-dir /proc",
                  "output folder '/proc' is not writable"},
        EarlyCase{"bench_missing_weather_image", "bench --set weather.image=/no/such-map.png",
                  "cannot open weather image"},
        EarlyCase{"demo_missing_weather_image", "demo --scene SCENE", "cannot open weather image"},
        EarlyCase{"demo_unwritable_screenshot", "demo --screenshot /proc/x.png",
                  "output folder '/proc' is not writable"}),
    [](const ::testing::TestParamInfo<EarlyCase>& info) { return info.param.name; });

}  // namespace
