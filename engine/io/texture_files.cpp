#include "io/texture_files.h"

#include <ImfRgbaFile.h>
#include <stb_image.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "io/image_writer.h"

namespace nimbus {
namespace fs = std::filesystem;

namespace {
constexpr char k_magic[8] = {'N', 'I', 'M', 'B', 'U', 'S', 'N', 'V'};
constexpr uint32_t k_version = 1;
constexpr size_t k_header_bytes = 8 + 6 * 4;

std::string describe(const ImageDesc& d) {
  return std::to_string(d.width) + "x" + std::to_string(d.height) + "x" + std::to_string(d.depth) +
         " " + format_name(d.format) + " volume with " + std::to_string(d.mip_levels) +
         " mip levels";
}
}  // namespace

VkDeviceSize packed_mip_chain_bytes(const ImageDesc& desc) {
  return estimate_bytes(desc);
}

void save_noise_file(const fs::path& path, const ImageDesc& desc, std::span<const uint8_t> texels) {
  if (texels.size() != packed_mip_chain_bytes(desc))
    throw IoError("internal: noise data for " + path.string() + " has the wrong size");
  std::vector<uint8_t> bytes(k_magic, k_magic + 8);
  for (uint32_t v : {k_version, desc.width, desc.height, desc.depth, desc.mip_levels,
                     static_cast<uint32_t>(desc.format)})
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
  bytes.insert(bytes.end(), texels.begin(), texels.end());
  write_file_atomically(path, bytes);
}

std::vector<uint8_t> load_noise_file(const fs::path& path, const ImageDesc& expected) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw IoError("cannot open noise file '" + path.string() +
                  "' (nimbus bake-noise --out DIR writes them)");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  if (bytes.size() < k_header_bytes || std::memcmp(bytes.data(), k_magic, 8) != 0)
    throw IoError("'" + path.string() + "' is not a Nimbus noise file");
  auto u32 = [&](size_t i) {
    size_t o = 8 + 4 * i;
    return uint32_t(bytes[o]) | uint32_t(bytes[o + 1]) << 8 | uint32_t(bytes[o + 2]) << 16 |
           uint32_t(bytes[o + 3]) << 24;
  };
  if (u32(0) != k_version)
    throw IoError("'" + path.string() + "' is noise file version " + std::to_string(u32(0)) +
                  "; this Nimbus reads version " + std::to_string(k_version));
  ImageDesc found{u32(1), u32(2), u32(3), u32(4), static_cast<VkFormat>(u32(5))};
  if (!(found == expected))
    throw IoError("'" + path.string() + "' holds a " + describe(found) + "; expected " +
                  describe(expected));
  const size_t want = packed_mip_chain_bytes(expected);
  const size_t have = bytes.size() - k_header_bytes;
  if (have != want)
    throw IoError("'" + path.string() + "' is " + (have < want ? "truncated" : "too long") + ": " +
                  std::to_string(have) + " bytes of texels, expected " + std::to_string(want));
  return std::vector<uint8_t>(bytes.begin() + k_header_bytes, bytes.end());
}

Rgba8Image load_weather_image(const fs::path& path) {
  auto format = image_format_for(path);
  if (!format) throw IoError("weather image '" + path.string() + "' must be .png or .exr");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw IoError("cannot open weather image '" + path.string() + "'");
  Rgba8Image out;
  if (*format == ImageFileFormat::Png) {
    int w, h, n;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data)
      throw IoError("cannot read weather image '" + path.string() + "': " + stbi_failure_reason());
    out.width = static_cast<uint32_t>(w);
    out.height = static_cast<uint32_t>(h);
    out.pixels.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
  } else {
    try {
      Imf::RgbaInputFile file(path.c_str());
      Imath::Box2i box = file.dataWindow();
      int w = box.max.x - box.min.x + 1, h = box.max.y - box.min.y + 1;
      if (w > 4096 || h > 4096) throw IoError("too large");
      std::vector<Imf::Rgba> px(size_t(w) * h);
      file.setFrameBuffer(px.data() - box.min.x - size_t(box.min.y) * w, 1, w);
      file.readPixels(box.min.y, box.max.y);
      out.width = static_cast<uint32_t>(w);
      out.height = static_cast<uint32_t>(h);
      out.pixels.resize(px.size() * 4);
      auto to8 = [](float v) {
        return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
      };
      for (size_t i = 0; i < px.size(); ++i) {
        out.pixels[4 * i + 0] = to8(px[i].r);
        out.pixels[4 * i + 1] = to8(px[i].g);
        out.pixels[4 * i + 2] = to8(px[i].b);
        out.pixels[4 * i + 3] = 255;
      }
    } catch (const std::exception& e) {
      throw IoError("cannot read weather image '" + path.string() + "': " + e.what());
    }
  }
  if (out.width > 4096 || out.height > 4096 || out.width == 0 || out.height == 0)
    throw IoError("weather image '" + path.string() + "' is " + std::to_string(out.width) + "x" +
                  std::to_string(out.height) + "; at most 4096x4096");
  return out;
}

}  // namespace nimbus
