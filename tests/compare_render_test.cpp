// nimbus compare's display space against the renderer's own tonemapping: the EXR and the PNG of
// the same frame, one through compare's copy of the tonemap curve and one through the tonemap
// pass, agree to 8-bit rounding. Fails when either side's curve changes alone.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "run_command.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

double printed_psnr(const std::string& output) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex("PSNR: ([0-9.]+) dB"))) return NAN;
  return std::stod(m[1]);
}

TEST(CompareRender, DisplaySpaceOfAnExrMatchesThePngOfTheSameFrame) {
  const fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "compare_render";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* ext : {"exr", "png"}) {
    CommandResult r = run_nimbus(
        "render --validation --scene sunset --width 48 --height 27 "
        "--frames 2 --set tonemap.exposure=1.5 --out " +
        (dir / (std::string("f.") + ext)).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string files = (dir / "f.exr").string() + " " + (dir / "f.png").string();
  CommandResult display = run_nimbus("compare --space display --exposure 1.5 " + files);
  ASSERT_EQ(display.exit_code, 0) << display.output;
  // Half-float input and 8-bit output: the PNG is within half a level (1/510) of the curve.
  EXPECT_GT(printed_psnr(display.output), 50.0) << display.output;
  EXPECT_NE(display.output.find("max abs error: 0.00"), std::string::npos) << display.output;
  // Another exposure is another picture: the test can fail.
  CommandResult wrong = run_nimbus("compare --space display --exposure 1 " + files);
  EXPECT_LT(printed_psnr(wrong.output), 40.0) << wrong.output;
}

}  // namespace
}  // namespace nimbus
