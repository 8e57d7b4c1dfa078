// `nimbus reference` from the command line: bad flags and files are one line and exit 2 before
// any GPU work, leaving no file; --resume adds samples to a reference EXR, which says how many
// it holds; a resumed file of another scene or size is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "io/image_writer.h"
#include "io/reference_exr.h"
#include "run_command.h"
#include "test_folder.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

const std::string k_small = " --width 8 --height 6 --spp 2 --max-bounces 4";

struct BadFlag {
  std::string name;
  std::string args;  // DIR: the test's folder
  std::string message;
};
void PrintTo(const BadFlag& flag, std::ostream* os) {
  *os << flag.name;
}

std::string with_dir(std::string text, const fs::path& dir) {
  for (size_t pos; (pos = text.find("DIR")) != std::string::npos;) text.replace(pos, 3, dir);
  return text;
}

class ReferenceBadFlags : public ::testing::TestWithParam<BadFlag> {};

TEST_P(ReferenceBadFlags, ExitCode2OneLineAndNoFile) {
  const fs::path dir = fresh_test_folder("reference_cli");
  // An EXR as `nimbus render` writes it (half RGBA) has no sample count: it cannot be resumed.
  write_exr(dir / "render.exr", 8, 6, std::vector<uint16_t>(8 * 6 * 4, 0x3c00));
  CommandResult r = run_nimbus("reference" + with_dir(GetParam().args, dir));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  const std::string message = with_dir(GetParam().message, dir);
  EXPECT_NE(r.output.find(message), std::string::npos)
      << "expected: " << message << "\ngot: " << r.output;
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "render.exr") << "left behind: " << entry.path();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ReferenceBadFlags,
    ::testing::Values(
        BadFlag{"zero_spp", " --spp 0 --out DIR/x.exr", "--spp: 0 is outside 1 to 1048576"},
        BadFlag{"bounces_not_a_number", " --max-bounces many --out DIR/x.exr",
                "'many' is not a whole number (1 to 1024)"},
        BadFlag{"png_out", k_small + " --out DIR/x.png", "must be an .exr"},
        BadFlag{"missing_folder", k_small + " --out DIR/no/x.exr", "does not exist"},
        BadFlag{"unknown_scene", k_small + " --scene nowhere --out DIR/x.exr", "nowhere"},
        BadFlag{"bad_key", k_small + " --set clouds.density=99 --out DIR/x.exr", "clouds.density"},
        BadFlag{"resume_missing", k_small + " --resume DIR/none.exr --out DIR/x.exr",
                "cannot open 'DIR/none.exr'"},
        BadFlag{"resume_a_render", k_small + " --resume DIR/render.exr --out DIR/x.exr",
                "holds no reference sample count"},
        BadFlag{"furnace_negative", k_small + " --white-furnace -1 --out DIR/x.exr",
                "--white-furnace"}),
    [](const ::testing::TestParamInfo<BadFlag>& info) { return info.param.name; });

TEST(ReferenceCli, ResumeAddsSamplesAndRefusesAnotherScene) {
  const fs::path dir = fresh_test_folder("reference_cli");
  const std::string a = (dir / "a.exr").string(), b = (dir / "b.exr").string(),
                    c = (dir / "c.exr").string();
  ASSERT_EQ(run_nimbus("reference" + k_small + " --out " + a).exit_code, 0);
  CommandResult resumed = run_nimbus("reference" + k_small + " --resume " + a + " --out " + b);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("4 samples a pixel, 2 new"), std::string::npos) << resumed.output;
  ASSERT_EQ(
      run_nimbus("reference --width 8 --height 6 --spp 4 --max-bounces 4 --out " + c).exit_code, 0);
  const ReferenceImage two = read_reference_exr(a), four = read_reference_exr(b),
                       once = read_reference_exr(c);
  EXPECT_EQ(two.spp, 2u);
  EXPECT_EQ(four.spp, 4u);
  EXPECT_EQ(once.spp, 4u);
  ASSERT_EQ(four.rgba.size(), once.rgba.size());
  double largest = 0, peak = 0;
  for (size_t i = 0; i < once.rgba.size(); ++i) {
    largest = std::max(largest, double(std::abs(four.rgba[i] - once.rgba[i])));
    peak = std::max(peak, double(std::abs(once.rgba[i])));
  }
  EXPECT_LT(largest, 1e-5 * peak) << "2 + 2 resumed samples differ from 4 in one run";
  EXPECT_GT(peak, 0.0);

  CommandResult other =
      run_nimbus("reference" + k_small + " --scene sunset --resume " + a + " --out " + c);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find("a reference of another scene"), std::string::npos) << other.output;
  CommandResult size = run_nimbus(
      "reference --width 9 --height 6 --spp 2 --max-bounces 4 --resume " + a + " --out " + c);
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.output.find("is 8x6, not 9x6"), std::string::npos) << size.output;
}

}  // namespace
}  // namespace nimbus
