// `nimbus render --out frame_%04d.png`: every frame's target is checked before the device is
// created (a bad one is exit 2 and no frame written), and a frame that cannot be written later
// is a runtime failure (exit 1) that says which frames were written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.h"
#include "spawn_command.h"
#include "test_folder.h"

namespace {
namespace fs = std::filesystem;

fs::path out_dir() {
  return fresh_test_folder("sequence");
}

size_t files_under(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

size_t line_count(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

// A later frame's folder is missing: refused before frame 0 is rendered (it used to be written,
// and frame 2 then failed with exit 2).
TEST(Sequence, MissingFolderOfALaterFrameIsRefusedBeforeAnyFrame) {
  const fs::path dir = out_dir();
  fs::create_directories(dir / "take_0");
  fs::create_directories(dir / "take_1");
  CommandResult r = run_nimbus("render --width 32 --height 18 --frames 3 --out " +
                               (dir / "take_%d" / "frame.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("frame 2 of the sequence: output folder '" + (dir / "take_2").string() +
                          "' does not exist"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(files_under(dir), 0u) << "a frame was written before the refusal";
}

// A later frame's name is a folder: refused up front too, even without a device.
TEST(Sequence, LaterFrameNamedLikeAFolderIsRefusedBeforeTheDevice) {
  const fs::path dir = out_dir();
  fs::create_directories(dir / "f_3.png");
  CommandResult r = run_nimbus("render --width 32 --height 18 --frames 5 --out " +
                               (dir / "f_%d.png").string() + " --device no-such-device");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("frame 3 of the sequence: output '" + (dir / "f_3.png").string() +
                          "' is a folder"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(files_under(dir), 0u);
}

// Patterns that are not one %d conversion, all exit 2 with the same line.
TEST(Sequence, PatternsOtherThanOnePercentDAreRefused) {
  const fs::path dir = out_dir();
  for (const char* pattern : {"f_%s.png", "f_%d_%d.png", "f_%ld.png", "f_%1$d.png", "f_%-3d.png",
                              "f_%100d.png", "f_%.png", "f_%"}) {
    CommandResult r = run_nimbus("render --frames 2 --out " + (dir / pattern).string());
    EXPECT_EQ(r.exit_code, 2) << pattern << ": " << r.output;
    EXPECT_NE(r.output.find("may hold one %d"), std::string::npos) << pattern << ": " << r.output;
  }
  EXPECT_EQ(files_under(dir), 0u);
}

// A target that turns into a folder after the check: frame 29 cannot be written. Exit 1 (a
// runtime failure, as for a single file), the message says which frames were written, and they
// are all there, complete; no temporary is left.
TEST(Sequence, FrameThatCannotBeWrittenMidSequenceIsExit1AndNamesTheWrittenFrames) {
  const fs::path dir = out_dir();
  fs::create_directories(dir / "out");
  Spawned nimbus = spawn_command(std::string(NIMBUS_BINARY) +
                                     " render --width 32 --height 18 --frames 30 --out " +
                                     (dir / "out" / "f_%02d.png").string(),
                                 (dir / "log").string());
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  while (!fs::exists(dir / "out" / "f_00.png") && !has_exited(nimbus) &&
         std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  fs::create_directories(dir / "out" / "f_29.png");  // after the check, before frame 29
  const int code = wait_for_exit(nimbus, std::chrono::seconds(240));
  std::ifstream log_file(dir / "log");
  std::stringstream log;
  log << log_file.rdbuf();
  EXPECT_EQ(code, 1) << log.str();
  EXPECT_NE(log.str().find("frames 0 to 28 were written (" + (dir / "out" / "f_00.png").string() +
                           " to " + (dir / "out" / "f_28.png").string() + ")"),
            std::string::npos)
      << log.str();
  EXPECT_EQ(line_count(log.str()), 1u) << log.str();
  EXPECT_EQ(files_under(dir / "out"), 29u) << "frames 0 to 28, nothing else";
  for (int f = 0; f < 29; ++f) {
    char name[16];
    std::snprintf(name, sizeof name, "f_%02d.png", f);
    EXPECT_GT(fs::file_size(dir / "out" / name), 0u) << name;
  }
}

}  // namespace
