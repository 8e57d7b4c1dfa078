// The windowed demo under Xvfb on lavapipe, validation on: a resize and a minimise/restore in
// the middle of the run, then the presented image (UI hidden) against the offscreen render of
// the same scene; and the panels actually drawn when the UI is on.
#include <gtest/gtest.h>

#include "demo_support.h"
#include "image_compare.h"

namespace {
using namespace demo_support;

class Demo : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null") != 0)
      GTEST_SKIP() << "xvfb-run is not installed (cmake/install-deps.sh installs it)";
  }
};

TEST_F(Demo, SurvivesResizeAndMinimiseAndMatchesTheOffscreenRender) {
  fs::path shot = dir() / "presented.png", offscreen = dir() / "offscreen.png";
  fs::remove(shot);
  std::string out;
  ASSERT_EQ(run(demo("--no-ui --width 256 --height 144 --frames 18 --resize-at 3:320x180 "
                     "--minimize-at 6 --screenshot " +
                     shot.string()),
                &out),
            0)
      << out;
  ASSERT_EQ(run(std::string(NIMBUS_BINARY) + " render --width 320 --height 180 --frames 16 --out " +
                    offscreen.string(),
                &out),
            0)
      << out;
  int w, h, w2, h2;
  auto presented = load(shot, w, h);
  auto reference = load(offscreen, w2, h2);
  ASSERT_EQ(w, 320) << "the resize did not reach the swapchain";
  ASSERT_EQ(h, 180);
  auto diff = nimbus::testing::compare_rgba8(presented, reference);
  std::printf("demo after resize and minimise vs offscreen render: PSNR %.1f dB\n", diff.psnr_db);
  EXPECT_GE(diff.psnr_db, 35.0);
}

TEST_F(Demo, DrawsThePanels) {
  fs::path with_ui = dir() / "ui.png", without = dir() / "no-ui.png";
  std::string out;
  ASSERT_EQ(run(demo("--width 320 --height 240 --frames 4 --screenshot " + with_ui.string()), &out),
            0)
      << out;
  ASSERT_EQ(
      run(demo("--no-ui --width 320 --height 240 --frames 4 --screenshot " + without.string()),
          &out),
      0)
      << out;
  int w, h;
  auto a = load(with_ui, w, h);
  auto b = load(without, w, h);
  auto diff = nimbus::testing::compare_rgba8(a, b);
  EXPECT_GT(diff.changed_fraction, 0.1) << "the UI should cover part of the picture";
}

TEST_F(Demo, BadTestHookIsAnInputError) {
  std::string out;
  EXPECT_EQ(run(demo("--frames 1 --resize-at soon"), &out), 2) << out;
  EXPECT_NE(out.find("--resize-at wants FRAME:WIDTHxHEIGHT"), std::string::npos) << out;
}

TEST(DemoCommand, IsListedWithTheOtherCommandsForAMistypedOne) {
  std::string out;
  EXPECT_EQ(run(std::string(NIMBUS_BINARY) + " dmeo", &out), 2) << out;
  EXPECT_NE(out.find("unknown command 'dmeo'; commands: render, profile, bench, demo, bake-noise, "
                     "compare, reference, devices, scene-keys"),
            std::string::npos)
      << out;
}

}  // namespace
