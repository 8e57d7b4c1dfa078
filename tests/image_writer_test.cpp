#include <ImfChannelList.h>
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/image_writer.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

// Each test writes into its own folder: ctest runs the tests of this file in parallel, and the
// leftover-temporaries scan must only see its own test's files.
fs::path scratch(const std::string& name) {
  fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "image_writer" /
                 ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  fs::path p = dir / name;
  fs::remove(p);
  return p;
}

bool leftovers(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(ImageWriter, PngRoundTripsAndDeclaresSrgb) {
  const uint32_t w = 5, h = 3;
  std::vector<uint8_t> rgba(w * h * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<uint8_t>(i * 7);
  fs::path p = scratch("roundtrip.png");
  write_png(p, w, h, rgba);
  int x, y, n;
  unsigned char* back = stbi_load(p.c_str(), &x, &y, &n, 4);
  ASSERT_NE(back, nullptr) << stbi_failure_reason();
  EXPECT_EQ(x, 5);
  EXPECT_EQ(y, 3);
  EXPECT_EQ(std::vector<uint8_t>(back, back + rgba.size()), rgba);
  stbi_image_free(back);
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(bytes.find("sRGB"), 37u);  // the chunk right after IHDR
  EXPECT_FALSE(leftovers(p.parent_path()));
}

TEST(ImageWriter, ExrRoundTripsHalfFloatRgba) {
  const uint32_t w = 4, h = 2;
  std::vector<uint16_t> halves(w * h * 4);
  for (size_t i = 0; i < halves.size(); ++i) halves[i] = half(float(i) * 0.25f).bits();
  fs::path p = scratch("roundtrip.exr");
  write_exr(p, w, h, halves);
  Imf::RgbaInputFile file(p.c_str());
  const Imf::ChannelList& channels = file.header().channels();
  for (const char* c : {"R", "G", "B", "A"}) {
    ASSERT_NE(channels.findChannel(c), nullptr) << c;
    EXPECT_EQ(channels.findChannel(c)->type, Imf::HALF) << c;
  }
  Imath::Box2i box = file.dataWindow();
  ASSERT_EQ(box.max.x - box.min.x + 1, 4);
  ASSERT_EQ(box.max.y - box.min.y + 1, 2);
  std::vector<Imf::Rgba> pixels(w * h);
  file.setFrameBuffer(pixels.data(), 1, w);
  file.readPixels(box.min.y, box.max.y);
  EXPECT_EQ(float(pixels[5].g), (5 * 4 + 1) * 0.25f);
  EXPECT_FALSE(leftovers(p.parent_path()));
}

TEST(ImageWriter, BadOutputPathsAreRejectedBeforeWriting) {
  EXPECT_THROW(check_output_path("/nonexistent-folder/x.png"), IoError);
  EXPECT_THROW(check_output_path("x.jpg"), IoError);
  EXPECT_THROW(check_output_path("noextension"), IoError);
  EXPECT_EQ(check_output_path("x.PNG"), ImageFileFormat::Png);
  EXPECT_EQ(check_output_path("x.exr"), ImageFileFormat::Exr);
  std::vector<uint8_t> px(4);
  EXPECT_THROW(write_png("/nonexistent-folder/x.png", 1, 1, px), IoError);
}

}  // namespace
}  // namespace nimbus
