#include "io/texture_files.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include "io/image_decode.h"
#include "io/image_writer.h"
#include "io/input_file.h"

namespace nimbus {
namespace fs = std::filesystem;

namespace {
constexpr char k_magic[8] = {'N', 'I', 'M', 'B', 'U', 'S', 'N', 'V'};
constexpr uint32_t k_version = 2;  // 2: a CRC-32 after the texels; 1 had none
constexpr size_t k_header_bytes = 8 + 6 * 4;
constexpr size_t k_checksum_bytes = 4;

std::string describe(const ImageDesc& d) {
  return std::to_string(d.width) + "x" + std::to_string(d.height) + "x" + std::to_string(d.depth) +
         " " + format_name(d.format) + " volume with " + std::to_string(d.mip_levels) +
         " mip levels";
}

void append_u32(std::vector<uint8_t>& bytes, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

uint32_t little_endian_u32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// zlib's crc32 takes at most 4 GiB a call (uInt); noise volumes are megabytes, but stay general.
uint32_t crc32_of(std::span<const uint8_t> bytes, uint32_t crc = 0) {
  uLong c = crc;
  for (size_t at = 0; at < bytes.size();) {
    const size_t n = std::min<size_t>(bytes.size() - at, std::numeric_limits<uInt>::max());
    c = crc32(c, bytes.data() + at, static_cast<uInt>(n));
    at += n;
  }
  return static_cast<uint32_t>(c);
}

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}
}  // namespace

VkDeviceSize packed_mip_chain_bytes(const ImageDesc& desc) {
  return estimate_bytes(desc);
}

uint64_t noise_file_bytes(const ImageDesc& desc) {
  return k_header_bytes + packed_mip_chain_bytes(desc) + k_checksum_bytes;
}

void save_noise_file(const fs::path& path, const ImageDesc& desc, std::span<const uint8_t> texels) {
  if (texels.size() != packed_mip_chain_bytes(desc))
    throw IoError("internal: noise data for " + path.string() + " has the wrong size");
  std::vector<uint8_t> bytes(k_magic, k_magic + 8);
  for (uint32_t v : {k_version, desc.width, desc.height, desc.depth, desc.mip_levels,
                     static_cast<uint32_t>(desc.format)})
    append_u32(bytes, v);
  bytes.insert(bytes.end(), texels.begin(), texels.end());
  append_u32(bytes, crc32_of(bytes));
  write_file_atomically(path, bytes);
}

std::vector<uint8_t> load_noise_file(const fs::path& path, const ImageDesc& expected) {
  const uint64_t want = noise_file_bytes(expected);
  std::optional<InputFile> opened;
  try {
    // No cap here: the size is checked against the header's below, before anything more is read.
    opened.emplace(path, "noise file", std::numeric_limits<uint64_t>::max());
  } catch (const IoError& e) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(path, ec)))
      throw IoError(std::string(e.what()) + " (nimbus bake-noise --out DIR writes them)");
    throw;
  }
  const InputFile& file = *opened;
  uint8_t header[k_header_bytes];
  if (file.size() < k_header_bytes) throw IoError(file.name() + " is not a Nimbus noise file");
  file.read(0, header);
  if (std::memcmp(header, k_magic, 8) != 0)
    throw IoError(file.name() + " is not a Nimbus noise file");
  auto u32 = [&](size_t i) { return little_endian_u32(header + 8 + 4 * i); };
  if (u32(0) == 1)
    throw IoError(file.name() +
                  " is of format version 1, which has no checksum; bake it again with "
                  "nimbus bake-noise --out DIR");
  if (u32(0) != k_version)
    throw IoError(file.name() + " is of format version " + std::to_string(u32(0)) +
                  "; this Nimbus reads version " + std::to_string(k_version));
  ImageDesc found{u32(1), u32(2), u32(3), u32(4), static_cast<VkFormat>(u32(5))};
  if (!(found == expected))
    throw IoError(file.name() + " holds a " + describe(found) + "; expected " + describe(expected));
  if (file.size() != want)
    throw IoError(file.name() + " is " + (file.size() < want ? "truncated" : "too long") + ": " +
                  std::to_string(file.size()) + " bytes, expected " + std::to_string(want));
  std::vector<uint8_t> texels(packed_mip_chain_bytes(expected));
  uint8_t stored[k_checksum_bytes];
  file.read(k_header_bytes, texels);
  file.read(k_header_bytes + texels.size(), stored);
  const uint32_t computed = crc32_of(texels, crc32_of(header));
  if (little_endian_u32(stored) != computed)
    throw IoError(file.name() + " is damaged: its checksum is " + hex32(little_endian_u32(stored)) +
                  " but its contents give " + hex32(computed) +
                  "; bake it again with nimbus bake-noise --out DIR");
  return texels;
}

namespace {

// Both sides from 1 to k_max_weather_image_side, from the header, before decoding.
ImageSizeCheck weather_size_check(const std::string& name) {
  return [name](uint64_t w, uint64_t h) {
    constexpr uint32_t max = k_max_weather_image_side;
    if (w == 0 || h == 0 || w > max || h > max)
      throw IoError(name + " is " + size_text(w, h) + "; a weather map is 1x1 to " +
                    size_text(max, max));
  };
}

Rgba8Image load_weather_png(const InputFile& file) {
  DecodedPng png = decode_png(file, 4, weather_size_check(file.name()));
  return Rgba8Image{png.width, png.height, std::move(png.bytes)};
}

Rgba8Image load_weather_exr(const InputFile& file, const fs::path& path) {
  const DecodedExr exr =
      decode_exr(file, path, weather_size_check(file.name()),
                 "a weather map needs R (coverage), G (precipitation) and B (type)");
  Rgba8Image out;
  out.width = exr.width;
  out.height = exr.height;
  out.pixels.resize(exr.pixels.size() * 4);
  auto to8 = [](float v) {
    return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
  };
  for (size_t i = 0; i < exr.pixels.size(); ++i) {
    out.pixels[4 * i + 0] = to8(exr.pixels[i].r);
    out.pixels[4 * i + 1] = to8(exr.pixels[i].g);
    out.pixels[4 * i + 2] = to8(exr.pixels[i].b);
    out.pixels[4 * i + 3] = 255;
  }
  return out;
}

}  // namespace

Rgba8Image load_weather_image(const fs::path& path) {
  auto format = image_format_for(path);
  if (!format) throw IoError("weather image '" + path.string() + "' must be .png or .exr");
  InputFile file(path, "weather image", k_max_weather_file_bytes);
  if (*format == ImageFileFormat::Png) return load_weather_png(file);
  return load_weather_exr(file, path);
}

}  // namespace nimbus
