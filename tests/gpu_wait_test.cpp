// The wait for the GPU (vk/gpu_wait.h): no time limit unless NIMBUS_GPU_TIMEOUT_S sets one, so a
// big frame on a slow device renders instead of failing after a fixed minute; a limit that is
// set is kept (exit 1, the work named, nothing written); a value that is no limit is refused
// before any GPU work (exit 2).
#include "vk/gpu_wait.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "run_command.h"
#include "test_folder.h"
#include "vk/env_switch.h"

namespace {
namespace fs = std::filesystem;
using nimbus::parse_gpu_wait_policy;

TEST(GpuWait, NoLimitUnlessOneIsSet) {
  EXPECT_EQ(parse_gpu_wait_policy(nullptr).limit_s, 0.0);
  EXPECT_EQ(parse_gpu_wait_policy("").limit_s, 0.0);
  EXPECT_EQ(parse_gpu_wait_policy("90").limit_s, 90.0);
  EXPECT_EQ(parse_gpu_wait_policy("0.25").limit_s, 0.25);
  EXPECT_EQ(parse_gpu_wait_policy("1e6").limit_s, 1e6);
  // Notes start after 10 s and repeat every 30 s, limit or not.
  EXPECT_EQ(parse_gpu_wait_policy("90").first_note_s, 10.0);
  EXPECT_EQ(parse_gpu_wait_policy(nullptr).note_every_s, 30.0);
}

TEST(GpuWait, RefusesWhatIsNoLimit) {
  for (const char* bad : {"0", "-5", "abc", "10s", "inf", "nan", "0x10", "1e7", " 5", "5 "}) {
    try {
      parse_gpu_wait_policy(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const nimbus::EnvSwitchError& e) {
      EXPECT_NE(std::string(e.what()).find("NIMBUS_GPU_TIMEOUT_S='" + std::string(bad) + "'"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(GpuWait, AValueWithAControlCharacterStaysOneLineInTheMessage) {
  try {
    parse_gpu_wait_policy("5\n\x1b[2J");
    ADD_FAILURE() << "accepted a value with a newline";
  } catch (const nimbus::EnvSwitchError& e) {
    EXPECT_NE(std::string(e.what()).find("NIMBUS_GPU_TIMEOUT_S='5??[2J'"), std::string::npos)
        << e.what();
  }
}

TEST(GpuWait, NoteNamesTheWorkAndTheTime) {
  EXPECT_EQ(nimbus::gpu_wait_note("frame 3", 41.7),
            "note: the GPU is still working on frame 3 (41 s so far; no time limit is set, "
            "NIMBUS_GPU_TIMEOUT_S sets one)");
}

// A small two-frame render to `out` with NIMBUS_GPU_TIMEOUT_S=`limit`.
CommandResult render_with_limit(const std::string& limit, const fs::path& out) {
  return run_command("NIMBUS_GPU_TIMEOUT_S=" + limit + " " + std::string(NIMBUS_BINARY) +
                     " render --width 64 --height 36 --frames 2 --out '" + out.string() + "'");
}

TEST(GpuWait, ALimitThatIsSetIsKept) {
  const fs::path dir = fresh_test_folder("gpu_wait");
  const fs::path out = dir / "frame.png";
  // The noise bake alone takes longer than a millisecond on any device.
  CommandResult r = render_with_limit("0.001", out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("nimbus: the GPU did not finish frame 0 within NIMBUS_GPU_TIMEOUT_S="
                          "0.001 s"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("alidation"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir)) << "a file was left behind";
}

TEST(GpuWait, AGenerousLimitLetsTheFrameRender) {
  const fs::path dir = fresh_test_folder("gpu_wait");
  const fs::path out = dir / "frame.png";
  CommandResult r = render_with_limit("600", out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(GpuWait, ABadValueIsRefusedBeforeGpuWork) {
  const fs::path dir = fresh_test_folder("gpu_wait");
  const fs::path out = dir / "frame.png";
  // Refused before the device: the size does not matter.
  CommandResult r = render_with_limit("soon", out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output,
            "nimbus: NIMBUS_GPU_TIMEOUT_S='soon' is not a time limit: give seconds, more than 0 "
            "and at most 1e6, or leave it unset for no limit\n");
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
