// The files a user hands Nimbus, read without trusting them (GPU-free): scene files, noise
// volumes and weather images are refused before they are read when they are not regular files
// of a plausible size, a weather image's size comes from its header before any pixel is decoded,
// damage (a flipped byte, a broken PNG CRC, missing EXR channels) is an error, and every message
// is one line that names the file. The pictures `nimbus compare` reads get the same checks.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <thread>

#include "io/image_reader.h"
#include "io/image_writer.h"
#include "io/scene.h"
#include "io/texture_files.h"
#include "test_folder.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

fs::path scratch() {
  return fresh_test_folder("input_files");
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
}

// Peak resident memory of this process so far, in MiB.
double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// Runs `load` (which must throw) on another thread and returns its message; fails the test
// instead of hanging when it takes longer than 5 s (a FIFO without a writer blocks a reader
// forever: `unblock` then opens the FIFO's other end so that the thread can finish).
template <typename Load>
std::string error_within_5s(Load load, const fs::path& unblock = {}) {
  auto result = std::async(std::launch::async, [&]() -> std::string {
    try {
      load();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(loaded)";
  });
  if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    ADD_FAILURE() << "the loader was still waiting after 5 s";
    if (!unblock.empty()) std::ofstream(unblock) << "x";
  }
  return result.get();
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

std::string scene_error(const fs::path& path) {
  return error_within_5s([&] { load_scene(path); });
}

// ---- scene files ------------------------------------------------------------------------------

TEST(SceneFile, FifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path fifo = scratch() / "fifo.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string e = error_within_5s([&] { load_scene(fifo); }, fifo);
  EXPECT_EQ(e, "scene file '" + fifo.string() + "' is a FIFO, not a regular file");
}

TEST(SceneFile, DeviceIsRefusedBeforeReading) {
  // /dev/zero never ends: reading it whole would take all memory.
  EXPECT_EQ(scene_error("/dev/zero"),
            "scene file '/dev/zero' is a character device, not a regular file");
}

TEST(SceneFile, FolderIsRefused) {
  const fs::path dir = scratch() / "scene.json";
  fs::create_directories(dir);
  EXPECT_EQ(scene_error(dir), "scene file '" + dir.string() + "' is a folder");
}

TEST(SceneFile, AtMostOneMiBAndLargerIsRefusedUnread) {
  const fs::path dir = scratch();
  // Exactly the cap: a valid scene padded with spaces loads.
  const fs::path at_cap = dir / "at-cap.json";
  const std::string scene = R"({"sun": {"elevation_deg": 7}})";
  write_bytes(at_cap, scene + std::string(k_max_scene_file_bytes - scene.size(), ' '));
  ASSERT_EQ(fs::file_size(at_cap), k_max_scene_file_bytes);
  EXPECT_FLOAT_EQ(load_scene(at_cap).sun.elevation_deg, 7);
  // One byte more is refused; so is a sparse 64 GiB file, at once and without the memory.
  const fs::path over = dir / "over.json";
  write_bytes(over, std::string(k_max_scene_file_bytes + 1, ' '));
  EXPECT_EQ(scene_error(over),
            "scene file '" + over.string() + "' is 1048577 bytes; at most 1048576 bytes (1 MiB)");
  const fs::path huge = dir / "huge.json";
  write_bytes(huge, "{");
  fs::resize_file(huge, uint64_t(64) << 30);
  const double rss_before = peak_rss_mib();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_CONTAINS(scene_error(huge), "' is 68719476736 bytes (65536 MiB); at most 1048576 bytes");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_LT(peak_rss_mib() - rss_before, 16.0) << "MiB of memory taken for a refused file";
}

TEST(SceneFile, SymlinkLoopAndMissingNameTheFile) {
  const fs::path dir = scratch();
  fs::create_symlink(dir / "b.json", dir / "a.json");
  fs::create_symlink(dir / "a.json", dir / "b.json");
  EXPECT_EQ(scene_error(dir / "a.json"), "cannot open scene file '" + (dir / "a.json").string() +
                                             "': Too many levels of symbolic links");
  EXPECT_EQ(scene_error(dir / "missing.json"), "cannot open scene file '" +
                                                   (dir / "missing.json").string() +
                                                   "': No such file or directory");
}

TEST(SceneFile, UnreadableNamesTheFile) {
  const fs::path dir = scratch();
  const fs::path locked = dir / "locked.json";
  write_bytes(locked, "{}");
  fs::permissions(locked, fs::perms::none);
  if (access(locked.c_str(), R_OK) == 0) GTEST_SKIP() << "running as root: chmod 000 still reads";
  EXPECT_EQ(scene_error(locked),
            "cannot open scene file '" + locked.string() + "': Permission denied");
}

// ---- noise files ------------------------------------------------------------------------------

// A small volume in the noise file format (the real ones are megabytes and need the GPU).
const ImageDesc k_volume{
    .width = 4, .height = 4, .depth = 4, .mip_levels = 3, .format = VK_FORMAT_R8G8B8A8_UNORM};

std::vector<uint8_t> volume_texels() {
  std::vector<uint8_t> texels(estimate_bytes(k_volume));
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<uint8_t>(i * 37 + 11);
  return texels;
}

fs::path saved_volume(const fs::path& dir) {
  const fs::path path = dir / "volume.nvol";
  save_noise_file(path, k_volume, volume_texels());
  return path;
}

std::string noise_error(const fs::path& path) {
  return error_within_5s([&] { load_noise_file(path, k_volume); });
}

constexpr size_t k_noise_header = 32, k_noise_checksum = 4;

TEST(NoiseFile, RoundTripsWithAChecksumAfterTheTexels) {
  const fs::path path = saved_volume(scratch());
  EXPECT_EQ(fs::file_size(path), k_noise_header + estimate_bytes(k_volume) + k_noise_checksum);
  const std::string bytes = bytes_of(path);
  EXPECT_EQ(bytes[8], 2) << "format version";
  const uint32_t crc =
      crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size() - k_noise_checksum);
  uint32_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - k_noise_checksum, 4);  // little-endian host
  EXPECT_EQ(stored, crc);
  EXPECT_EQ(load_noise_file(path, k_volume), volume_texels());
}

TEST(NoiseFile, AFlippedByteAnywhereIsDamage) {
  const fs::path dir = scratch();
  const std::string good = bytes_of(saved_volume(dir));
  // A texel of level 0, of the last level, and the checksum itself.
  for (size_t at : {k_noise_header + 5, good.size() - k_noise_checksum - 1, good.size() - 2}) {
    std::string bad = good;
    bad[at] ^= 0x10;
    const fs::path path = dir / ("flipped-" + std::to_string(at) + ".nvol");
    write_bytes(path, bad);
    const std::string e = noise_error(path);
    EXPECT_EQ(e.rfind("noise file '" + path.string() + "' is damaged: its checksum is ", 0), 0u)
        << "byte " << at << ": " << e;
    EXPECT_CONTAINS(e, "bake it again");
  }
}

TEST(NoiseFile, Version1HasNoChecksumAndAsksToBakeAgain) {
  const fs::path dir = scratch();
  std::string v1 = bytes_of(saved_volume(dir));
  v1[8] = 1;
  v1.resize(v1.size() - k_noise_checksum);  // version 1: header and texels only
  const fs::path path = dir / "v1.nvol";
  write_bytes(path, v1);
  EXPECT_EQ(noise_error(path), "noise file '" + path.string() +
                                   "' is of format version 1, which has no checksum; bake it "
                                   "again with nimbus bake-noise --out DIR");
}

TEST(NoiseFile, FolderFifoAndHugeFilesAreRefusedUnread) {
  const fs::path dir = scratch();
  fs::create_directories(dir / "folder.nvol");
  EXPECT_EQ(noise_error(dir / "folder.nvol"),
            "noise file '" + (dir / "folder.nvol").string() + "' is a folder");
  const fs::path fifo = dir / "fifo.nvol";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_within_5s([&] { load_noise_file(fifo, k_volume); }, fifo),
            "noise file '" + fifo.string() + "' is a FIFO, not a regular file");
  // A right header on 64 GiB (sparse): refused from its size, without reading the texels.
  const fs::path huge = dir / "huge.nvol";
  write_bytes(huge, bytes_of(saved_volume(dir)));
  fs::resize_file(huge, uint64_t(64) << 30);
  const double rss_before = peak_rss_mib();
  EXPECT_EQ(noise_error(huge), "noise file '" + huge.string() +
                                   "' is too long: 68719476736 bytes, expected " +
                                   std::to_string(fs::file_size(dir / "volume.nvol")));
  EXPECT_LT(peak_rss_mib() - rss_before, 16.0) << "MiB of memory taken for a refused file";
  const fs::path truncated = dir / "truncated.nvol";
  const std::string good = bytes_of(dir / "volume.nvol");
  write_bytes(truncated, good.substr(0, good.size() - 1));
  EXPECT_CONTAINS(noise_error(truncated), "' is truncated: ");
}

// ---- weather images ---------------------------------------------------------------------------

std::vector<uint8_t> grey_pixels(uint32_t w, uint32_t h) {
  return std::vector<uint8_t>(size_t(w) * h * 4, 128);
}

std::string weather_error(const fs::path& path) {
  return error_within_5s([&] { load_weather_image(path); });
}

void put_be32(std::string& bytes, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = char(v >> (24 - 8 * i));
}

// The PNG of `path` with its IHDR saying `w` x `h` (and IHDR's CRC made right again): the
// header of a huge image around a tiny one's pixels.
void claim_png_size(const fs::path& path, uint32_t w, uint32_t h) {
  std::string png = bytes_of(path);
  ASSERT_EQ(png.substr(12, 4), "IHDR");
  put_be32(png, 16, w);
  put_be32(png, 20, h);
  put_be32(png, 29, crc32(0, reinterpret_cast<const Bytef*>(png.data() + 12), 17));
  write_bytes(path, png);
}

TEST(WeatherImage, OversizedPngIsRefusedFromItsHeaderBeforeDecoding) {
  const fs::path dir = scratch();
  // 4096 a side is the largest accepted.
  write_png(dir / "wide.png", 4096, 1, grey_pixels(4096, 1));
  EXPECT_EQ(load_weather_image(dir / "wide.png").width, 4096u);
  write_png(dir / "too-wide.png", 4097, 1, grey_pixels(4097, 1));
  EXPECT_EQ(weather_error(dir / "too-wide.png"),
            "weather image '" + (dir / "too-wide.png").string() +
                "' is 4097x1; a weather map is 1x1 to 4096x4096");
  // A header claiming 16384x16384: decoding would take gigabytes; refused at once.
  const fs::path huge = dir / "huge.png";
  write_png(huge, 1, 1, grey_pixels(1, 1));
  claim_png_size(huge, 16384, 16384);
  const double rss_before = peak_rss_mib();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(weather_error(huge), "weather image '" + huge.string() +
                                     "' is 16384x16384; a weather map is 1x1 to 4096x4096");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_LT(peak_rss_mib() - rss_before, 16.0) << "MiB of memory taken for a refused image";
}

TEST(WeatherImage, PngWithABrokenCrcIsRefused) {
  const fs::path dir = scratch();
  const fs::path good = dir / "good.png";
  std::vector<uint8_t> pixels = grey_pixels(8, 8);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t(i * 13);
  write_png(good, 8, 8, pixels);
  ASSERT_EQ(load_weather_image(good).pixels, pixels);
  const std::string png = bytes_of(good);
  const size_t idat = png.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  // A flipped bit in IDAT's data (its CRC now wrong), and one in IHDR's stored CRC.
  for (size_t at : {idat + 6, size_t(29)}) {
    std::string bad = png;
    bad[at] ^= 0x01;
    const fs::path path = dir / ("bad-" + std::to_string(at) + ".png");
    write_bytes(path, bad);
    EXPECT_EQ(weather_error(path), "weather image '" + path.string() + "' is damaged: chunk " +
                                       (at == 29 ? "IHDR" : "IDAT") + " fails its CRC check");
  }
  // Cut before IEND.
  const fs::path cut = dir / "cut.png";
  write_bytes(cut, png.substr(0, png.size() - 12));
  EXPECT_EQ(weather_error(cut),
            "weather image '" + cut.string() + "' is truncated: it ends before its IEND chunk");
  write_bytes(dir / "text.png", "not a picture");
  EXPECT_EQ(weather_error(dir / "text.png"),
            "weather image '" + (dir / "text.png").string() + "' is not a PNG file");
}

// An EXR of `w` x `h` half pixels with only the channels named.
void write_exr_channels(const fs::path& path, int w, int h, const std::vector<std::string>& names) {
  Imf::Header header(w, h);
  for (const std::string& n : names) header.channels().insert(n, Imf::Channel(Imf::HALF));
  Imf::OutputFile file(path.c_str(), header);
  std::vector<uint16_t> plane(size_t(w) * h, 0x3c00);  // 1.0 as a half
  Imf::FrameBuffer fb;
  for (const std::string& n : names)
    fb.insert(n, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(plane.data()), 2, 2 * size_t(w)));
  file.setFrameBuffer(fb);
  file.writePixels(h);
}

TEST(WeatherImage, ExrWithoutRgbChannelsIsRefusedNamingThem) {
  const fs::path dir = scratch();
  write_exr_channels(dir / "rgb.exr", 4, 4, {"R", "G", "B"});
  EXPECT_EQ(load_weather_image(dir / "rgb.exr").pixels[0], 255);
  write_exr_channels(dir / "rg.exr", 4, 4, {"R", "G"});
  EXPECT_EQ(weather_error(dir / "rg.exr"),
            "weather image '" + (dir / "rg.exr").string() +
                "' has no B channel; a weather map needs R (coverage), G (precipitation) and B "
                "(type)");
  write_exr_channels(dir / "y.exr", 4, 4, {"Y"});
  EXPECT_CONTAINS(weather_error(dir / "y.exr"), "' has no R, G, B channel; ");
  write_exr_channels(dir / "wide.exr", 4097, 1, {"R", "G", "B"});
  EXPECT_EQ(weather_error(dir / "wide.exr"), "weather image '" + (dir / "wide.exr").string() +
                                                 "' is 4097x1; a weather map is 1x1 to 4096x4096");
}

TEST(WeatherImage, FifoAndFolderAreRefused) {
  const fs::path dir = scratch();
  const fs::path fifo = dir / "fifo.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_within_5s([&] { load_weather_image(fifo); }, fifo),
            "weather image '" + fifo.string() + "' is a FIFO, not a regular file");
  fs::create_directories(dir / "folder.exr");
  EXPECT_EQ(weather_error(dir / "folder.exr"),
            "weather image '" + (dir / "folder.exr").string() + "' is a folder");
}

// The pictures `nimbus compare` reads go through the same checks as a weather map's.
std::string picture_error(const fs::path& path) {
  return error_within_5s([&] { read_rgb_image(path); });
}

TEST(ComparePicture, DamagedPngFifoAndExrWithoutGreenAreRefusedNamingTheFile) {
  const fs::path dir = scratch();
  const fs::path good = dir / "good.png";
  write_png(good, 8, 8, grey_pixels(8, 8));
  EXPECT_EQ(read_rgb_image(good).width, 8u);
  std::string png = bytes_of(good);
  png[png.find("IDAT") + 6] ^= 0x01;
  write_bytes(dir / "bad.png", png);
  EXPECT_EQ(picture_error(dir / "bad.png"), "image '" + (dir / "bad.png").string() +
                                                "' is damaged: chunk IDAT fails its CRC check");
  const fs::path huge = dir / "huge.png";
  write_png(huge, 1, 1, grey_pixels(1, 1));
  claim_png_size(huge, 16385, 2);
  EXPECT_EQ(picture_error(huge), "image '" + huge.string() +
                                     "' is 16385x2; pictures to compare are at most 16384x16384");
  const fs::path fifo = dir / "fifo.exr";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_within_5s([&] { read_rgb_image(fifo); }, fifo),
            "image '" + fifo.string() + "' is a FIFO, not a regular file");
  write_exr_channels(dir / "rb.exr", 4, 4, {"R", "B"});
  EXPECT_EQ(picture_error(dir / "rb.exr"),
            "image '" + (dir / "rb.exr").string() +
                "' has no G channel; a picture to compare needs R, G and B");
  write_exr_channels(dir / "rgb.exr", 4, 4, {"R", "G", "B"});
  EXPECT_EQ(read_rgb_image(dir / "rgb.exr").rgb[0], 1.0f);
}

// A data window far from the origin is read through integers, not by moving a pointer out of
// its buffer (undefined behaviour, and a wild address for a window near the int limits).
TEST(ComparePicture, ExrWhoseDataWindowLiesFarFromTheOriginIsRead) {
  const fs::path path = scratch() / "far.exr";
  constexpr int k_far = 100000000;
  const Imath::Box2i window(Imath::V2i(k_far, k_far), Imath::V2i(k_far + 3, k_far + 1));
  Imf::Header header(Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(3, 1)), window);
  for (const char* n : {"R", "G", "B"}) header.channels().insert(n, Imf::Channel(Imf::HALF));
  {
    Imf::OutputFile file(path.c_str(), header);
    std::vector<uint16_t> plane(4 * 2, 0x3800);  // 0.5 as a half
    const uintptr_t origin = uintptr_t(int64_t(k_far) + int64_t(k_far) * 4) * 2;
    char* base = reinterpret_cast<char*>(reinterpret_cast<uintptr_t>(plane.data()) - origin);
    Imf::FrameBuffer fb;
    for (const char* n : {"R", "G", "B"}) fb.insert(n, Imf::Slice(Imf::HALF, base, 2, 8));
    file.setFrameBuffer(fb);
    file.writePixels(2);
  }
  const RgbImage picture = read_rgb_image(path);
  EXPECT_EQ(picture.width, 4u);
  EXPECT_EQ(picture.height, 2u);
  EXPECT_EQ(picture.rgb.back(), 0.5f);
}

}  // namespace
}  // namespace nimbus
