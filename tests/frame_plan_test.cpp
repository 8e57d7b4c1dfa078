// Pins the compiled render graph of the real frame (`nimbus render --print-plan`): the passes in
// order, every barrier with its stages, accesses and layouts, aliasing and memory. A change to
// the frame's synchronisation must be deliberate: it fails here until the pinned plan is
// regenerated (NIMBUS_UPDATE_GOLDENS=1 ctest -R FramePlan) and the commit says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.h"
#include "vk/env_switch.h"

namespace {
namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first line that differs, for a readable failure.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ga = bool(std::getline(sa, la)), gb = bool(std::getline(sb, lb));
    if (!ga && !gb) return "none";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ":\n  pinned: " + (ga ? la : "<end>") +
             "\n  now:    " + (gb ? lb : "<end>");
  }
}

struct PinnedPlan {
  std::string name;
  std::string args;
};

class FramePlan : public ::testing::TestWithParam<PinnedPlan> {};

TEST_P(FramePlan, MatchesThePinnedPlan) {
  const fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "frame_plan" / GetParam().name;
  fs::create_directories(dir);
  // stdout is the plan; the "wrote ..." report on stderr is not part of it.
  const CommandResult r = run_nimbus(
      "render --validation --width 320 --height 180 --frames 1 "
      "--print-plan " +
          GetParam().args + " --out " + (dir / "frame.png").string(),
      false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string& plan = r.output;
  ASSERT_NE(plan.find("render graph:"), std::string::npos) << plan;
  const fs::path pinned =
      fs::path(NIMBUS_SOURCE_DIR) / "tests" / "golden" / ("plan-" + GetParam().name + ".txt");
  if (nimbus::env_switch("NIMBUS_UPDATE_GOLDENS")) {  // =0 or =false: compare, do not write
    std::ofstream(pinned, std::ios::binary) << plan;
    GTEST_SKIP() << "wrote " << pinned;
  }
  ASSERT_TRUE(fs::exists(pinned)) << pinned
                                  << " (create: NIMBUS_UPDATE_GOLDENS=1 ctest -R FramePlan)";
  const std::string expected = read_file(pinned);
  if (plan != expected) std::ofstream(dir / "plan.actual.txt", std::ios::binary) << plan;
  EXPECT_EQ(plan, expected) << "the frame's plan changed; first difference at "
                            << first_difference(expected, plan) << "\n(full plan in "
                            << (dir / "plan.actual.txt") << ")";
}

INSTANTIATE_TEST_SUITE_P(Frames, FramePlan,
                         ::testing::Values(PinnedPlan{"default", ""},
                                           PinnedPlan{"no-temporal", "--no-temporal"}),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
