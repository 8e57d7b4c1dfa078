// nimbus compare and the metrics behind it (timing/image_metrics.h), with no GPU: identical
// images are "identical" at infinite PSNR, a known perturbation gives the PSNR its RMSE gives,
// and bad input (another size, an unreadable file, a bad --diff path) exits 2 naming it.
#include <gtest/gtest.h>

#include <Imath/half.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "io/image_reader.h"
#include "io/image_writer.h"
#include "run_command.h"
#include "timing/image_metrics.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

fs::path out_dir(const char* name) {
  fs::path d = fs::path(NIMBUS_TEST_OUTPUT_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

constexpr uint32_t k_w = 24, k_h = 16;

// Values k / 1024 in [0, 1), exact in half floats, with one pixel at 1 (the peak).
std::vector<float> reference_rgb() {
  std::vector<float> rgb(k_w * k_h * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = float((i * 37) % 1024) / 1024.0f;
  rgb[5] = 1.0f;
  return rgb;
}

// +0.25 on the red of every 4th pixel: exact in half floats below 2.
std::vector<float> perturbed(std::vector<float> rgb, size_t* changed = nullptr) {
  size_t n = 0;
  for (size_t p = 0; p < rgb.size() / 3; p += 4, ++n) rgb[3 * p] += 0.25f;
  if (changed) *changed = n;
  return rgb;
}

void write_exr_rgb(const fs::path& path, uint32_t w, uint32_t h, const std::vector<float>& rgb) {
  std::vector<uint16_t> halves;
  for (size_t p = 0; p < size_t(w) * h; ++p) {
    for (int c = 0; c < 3; ++c) halves.push_back(Imath::half(rgb[3 * p + c]).bits());
    halves.push_back(Imath::half(1.0f).bits());
  }
  write_exr(path, w, h, halves);
}

double printed_psnr(const std::string& output) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex("PSNR: ([0-9.]+) dB"))) return NAN;
  return std::stod(m[1]);
}

TEST(ImageMetrics, IdenticalImagesHaveInfinitePsnr) {
  const std::vector<float> a = reference_rgb();
  ImageMetrics m = compare_images(a, a);
  EXPECT_TRUE(m.identical());
  EXPECT_TRUE(std::isinf(m.psnr_db));
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_EQ(m.max_abs, 0.0);
  EXPECT_EQ(m.mean_relative_luminance, 0.0);
}

TEST(ImageMetrics, AKnownPerturbationGivesThePsnrOfItsRmse) {
  const std::vector<float> a = reference_rgb();
  size_t changed = 0;
  const std::vector<float> b = perturbed(a, &changed);
  const double mse = changed * 0.25 * 0.25 / double(a.size());
  ImageMetrics m = compare_images(a, b);
  EXPECT_DOUBLE_EQ(m.peak, 1.0);  // the largest value of A
  EXPECT_NEAR(m.mse, mse, 1e-12);
  EXPECT_NEAR(m.rmse, std::sqrt(mse), 1e-9);
  EXPECT_NEAR(m.psnr_db, 10.0 * std::log10(1.0 / mse), 1e-9);
  EXPECT_NEAR(m.max_abs, 0.25, 1e-7);
  // Another peak moves the PSNR by 20 log10 of the ratio.
  EXPECT_NEAR(compare_images(a, b, 4.0).psnr_db, m.psnr_db + 20.0 * std::log10(4.0), 1e-9);
}

TEST(ImageMetrics, DisplaySpaceOfAPngIsItsBytesAndLinearDecodesSrgb) {
  RgbImage png{.width = 1, .height = 1, .rgb = {0.0f, 0.5f, 1.0f}, .format = ImageFileFormat::Png};
  EXPECT_EQ(to_compare_space(png, CompareSpace::Display), png.rgb);
  std::vector<float> lin = to_compare_space(png, CompareSpace::Linear);
  EXPECT_NEAR(lin[0], 0.0f, 1e-7);
  EXPECT_NEAR(lin[1], 0.21404f, 1e-4);  // sRGB 0.5 is 21.4% linear
  EXPECT_NEAR(lin[2], 1.0f, 1e-6);
  // An EXR's display value: the tonemap curve (black stays black, more light is brighter).
  RgbImage exr{.width = 1, .height = 1, .rgb = {0.0f, 0.5f, 4.0f}, .format = ImageFileFormat::Exr};
  std::vector<float> d = to_compare_space(exr, CompareSpace::Display);
  EXPECT_NEAR(d[0], 0.0f, 1e-6);
  EXPECT_GT(d[1], 0.0f);
  EXPECT_GT(d[2], d[1]);
  EXPECT_LE(d[2], 1.0f);
}

TEST(ImageMetrics, HeatMapIsBlackWhereEqualAndWhiteAtFullScale) {
  std::vector<float> a = {0, 0, 0, 0, 0, 0}, b = {0, 0, 0, 0.5f, 0, 0};
  std::vector<uint8_t> map = error_heatmap(a, b, 0.5);
  ASSERT_EQ(map.size(), 8u);
  EXPECT_EQ(std::vector<uint8_t>(map.begin(), map.begin() + 4),
            (std::vector<uint8_t>{0, 0, 0, 255}));
  EXPECT_EQ(std::vector<uint8_t>(map.begin() + 4, map.end()),
            (std::vector<uint8_t>{255, 255, 255, 255}));
}

TEST(CompareCommand, IdenticalExrsAreIdentical) {
  const fs::path dir = out_dir("compare_identical");
  write_exr_rgb(dir / "a.exr", k_w, k_h, reference_rgb());
  CommandResult r = run_nimbus("compare " + (dir / "a.exr").string() + " " +
                               (dir / "a.exr").string() + " --min-psnr 200");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("PSNR: inf dB (identical)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("RMSE: 0\n"), std::string::npos) << r.output;
}

TEST(CompareCommand, KnownPerturbationPrintsTheFormulasPsnrAndWritesTheDiff) {
  const fs::path dir = out_dir("compare_perturbed");
  const std::vector<float> a = reference_rgb();
  size_t changed = 0;
  const std::vector<float> b = perturbed(a, &changed);
  write_exr_rgb(dir / "a.exr", k_w, k_h, a);
  write_exr_rgb(dir / "b.exr", k_w, k_h, b);
  const double rmse = std::sqrt(changed * 0.25 * 0.25 / double(a.size()));
  const double expected = 20.0 * std::log10(1.0 / rmse);  // peak 1: A's largest value
  const std::string files = (dir / "a.exr").string() + " " + (dir / "b.exr").string();
  CommandResult r = run_nimbus("compare " + files + " --diff " + (dir / "diff.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(printed_psnr(r.output), expected, 0.001) << r.output;
  EXPECT_NE(r.output.find("peak 1 (the largest value of A)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("max abs error: 0.25\n"), std::string::npos) << r.output;
  RgbImage diff = read_rgb_image(dir / "diff.png");
  EXPECT_EQ(diff.width, k_w);
  EXPECT_EQ(diff.height, k_h);
  EXPECT_EQ(diff.rgb[0], 1.0f) << "pixel 0 is perturbed: full scale, white";
  EXPECT_EQ(diff.rgb[3], 0.0f) << "pixel 1 is not: black";

  // --min-psnr: exit 1 below it, 0 at or above it.
  EXPECT_EQ(
      run_nimbus("compare " + files + " --min-psnr " + std::to_string(expected + 1)).exit_code, 1);
  EXPECT_EQ(
      run_nimbus("compare " + files + " --min-psnr " + std::to_string(expected - 1)).exit_code, 0);
  // --peak 2: 20 log10(2) dB more.
  EXPECT_NEAR(printed_psnr(run_nimbus("compare " + files + " --peak 2").output),
              expected + 20.0 * std::log10(2.0), 0.001);
}

TEST(CompareCommand, PngsInDisplaySpaceUseTheirBytes) {
  const fs::path dir = out_dir("compare_png");
  std::vector<uint8_t> a(k_w * k_h * 4, 255), b;
  for (size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3) a[i] = uint8_t((i * 7) % 200);
  b = a;
  b[0] += 51;  // one channel of one pixel off by 51 / 255 = 0.2
  write_png(dir / "a.png", k_w, k_h, a);
  write_png(dir / "b.png", k_w, k_h, b);
  const double mse = 0.2 * 0.2 / double(k_w * k_h * 3);
  CommandResult r = run_nimbus("compare --space display " + (dir / "a.png").string() + " " +
                               (dir / "b.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(printed_psnr(r.output), 10.0 * std::log10(1.0 / mse), 0.001) << r.output;
}

TEST(CompareCommand, BadInputExitsTwoWithOneLineNamingIt) {
  const fs::path dir = out_dir("compare_bad");
  write_exr_rgb(dir / "a.exr", k_w, k_h, reference_rgb());
  write_exr_rgb(dir / "small.exr", k_w / 2, k_h, std::vector<float>(k_w / 2 * k_h * 3, 0.5f));
  { std::ofstream(dir / "junk.exr") << "not an image"; }
  const std::string a = (dir / "a.exr").string();
  const std::string text_file = (dir / "a.txt").string();
  struct Case {
    std::string args, message;
  } cases[] = {
      {a + " " + (dir / "small.exr").string(), "images differ in size: '" + a + "' is 24x16, '" +
                                                   (dir / "small.exr").string() + "' is 12x16"},
      {a + " " + (dir / "missing.exr").string(),
       "cannot open image '" + (dir / "missing.exr").string() + "'"},
      {a + " " + (dir / "junk.exr").string(), "cannot read image '" + (dir / "junk.exr").string()},
      {a + " " + text_file, "'" + text_file + "' is neither"},
      {a + " " + a + " --diff " + (dir / "no-folder" / "d.png").string(), "--diff: "},
      {a + " " + a + " --diff " + (dir / "d.exr").string(), "must be a .png"},
      {a + " " + a + " --space sideways", "--space"},
      {a, "B is required"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    CommandResult r = run_nimbus("compare " + c.args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "d.exr"));
}

}  // namespace
}  // namespace nimbus
