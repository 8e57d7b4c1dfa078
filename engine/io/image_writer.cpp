#include "io/image_writer.h"

#include "io/atomic_file.h"

#include <ImfRgbaFile.h>
#include <stb_image_write.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <vector>

namespace nimbus {
namespace fs = std::filesystem;

namespace {

// PNG chunk "sRGB" (rendering intent 0, perceptual) inserted after IHDR, which is always the
// first chunk: 8-byte signature, then length(4) type(4) data(13) crc(4).
std::vector<uint8_t> with_srgb_chunk(const std::vector<uint8_t>& png) {
  const size_t ihdr_end = 8 + 4 + 4 + 13 + 4;
  if (png.size() < ihdr_end) throw IoError("internal: PNG encoder returned a truncated file");
  const uint8_t body[] = {'s', 'R', 'G', 'B', 0};  // type and data
  const uint32_t crc = static_cast<uint32_t>(crc32(0, body, 5));
  // Big-endian length 1, the body, the CRC of the body: a fixed 13 bytes.
  const std::array<uint8_t, 13> chunk = {0,
                                         0,
                                         0,
                                         1,
                                         body[0],
                                         body[1],
                                         body[2],
                                         body[3],
                                         body[4],
                                         static_cast<uint8_t>(crc >> 24),
                                         static_cast<uint8_t>(crc >> 16),
                                         static_cast<uint8_t>(crc >> 8),
                                         static_cast<uint8_t>(crc)};
  std::vector<uint8_t> out;
  out.reserve(png.size() + chunk.size());
  out.insert(out.end(), png.begin(), png.begin() + ihdr_end);
  out.insert(out.end(), chunk.begin(), chunk.end());
  out.insert(out.end(), png.begin() + ihdr_end, png.end());
  return out;
}

}  // namespace

std::optional<ImageFileFormat> image_format_for(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return ImageFileFormat::Png;
  if (ext == ".exr") return ImageFileFormat::Exr;
  return std::nullopt;
}

ImageFileFormat check_output_path(const fs::path& path) {
  if (path.empty()) throw IoError("the output file name is empty");
  if (!path.has_filename())  // "frames/": a folder, where a file name belongs
    throw IoError("output '" + path.string() + "' ends in '/'; give a file name (e.g. " +
                  (path / "frame.png").string() + ")");
  auto format = image_format_for(path);
  if (!format)
    throw IoError("output '" + path.string() + "' has an unknown extension; use .png or .exr");
  check_output_file_path(path);
  return *format;
}

void write_exr(const fs::path& path, uint32_t width, uint32_t height,
               std::span<const uint16_t> rgba_half) {
  if (rgba_half.size() != size_t(width) * height * 4)
    throw IoError("internal: EXR pixel count does not match " + std::to_string(width) + "x" +
                  std::to_string(height));
  // Imf::Rgba is four 16-bit halves, the layout of VK_FORMAT_R16G16B16A16_SFLOAT.
  static_assert(sizeof(Imf::Rgba) == 8);
  write_atomically(path, [&](const fs::path& temp) {
    try {
      Imf::RgbaOutputFile file(temp.c_str(), static_cast<int>(width), static_cast<int>(height),
                               Imf::WRITE_RGBA, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y,
                               Imf::ZIP_COMPRESSION);
      file.setFrameBuffer(reinterpret_cast<const Imf::Rgba*>(rgba_half.data()), 1, width);
      file.writePixels(static_cast<int>(height));
    } catch (const std::exception& e) {
      throw IoError("cannot write " + path.string() + ": " + e.what());
    }
  });
}

void write_png(const fs::path& path, uint32_t width, uint32_t height,
               std::span<const uint8_t> rgba) {
  if (rgba.size() != size_t(width) * height * 4)
    throw IoError("internal: PNG pixel count does not match " + std::to_string(width) + "x" +
                  std::to_string(height));
  std::vector<uint8_t> encoded;
  auto sink = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(sink, &encoded, static_cast<int>(width), static_cast<int>(height), 4,
                              rgba.data(), static_cast<int>(width * 4)))
    throw IoError("cannot encode PNG " + path.string());
  write_file_atomically(path, with_srgb_chunk(encoded));
}

}  // namespace nimbus
