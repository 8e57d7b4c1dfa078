// Texture data on disk: baked noise volumes (Nimbus's own small format, every mip level) and
// weather-map images (PNG or EXR).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/atomic_file.h"
#include "vk/image_desc.h"

namespace nimbus {

// Bytes of all mip levels of `desc`, level 0 first, tightly packed.
VkDeviceSize packed_mip_chain_bytes(const ImageDesc& desc);

// Noise volume file, version 2: magic "NIMBUSNV", then little-endian uint32 version (2), width,
// height, depth, mip levels, VkFormat (a 32-byte header), then packed_mip_chain_bytes() of texel
// data, then the little-endian uint32 CRC-32 (zlib's) of every byte before it. Version 1 had no
// checksum.
void save_noise_file(const std::filesystem::path& path, const ImageDesc& desc,
                     std::span<const uint8_t> texels);
// Throws IoError naming the file when it is missing, unreadable, not a regular file, not a noise
// file, of another version, size or format than `expected`, truncated, too long, or damaged
// (its checksum does not match). Only the header is read before the size is known to be right.
std::vector<uint8_t> load_noise_file(const std::filesystem::path& path, const ImageDesc& expected);

// Noise file size for `desc`: header, texels, checksum.
uint64_t noise_file_bytes(const ImageDesc& desc);

struct Rgba8Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGBA, 4 bytes a pixel
};

// A weather map is at most this many texels a side; larger is refused from the image's header,
// before any pixel is decoded.
constexpr uint32_t k_max_weather_image_side = 4096;
// ... and a file of at most this many bytes (a 4096x4096 16-bit RGBA PNG stored without
// compression is 128 MiB; an EXR of 32-bit float RGBA, 256 MiB).
constexpr uint64_t k_max_weather_file_bytes = uint64_t(512) << 20;

// A weather map from PNG (8- or 16-bit; every chunk's CRC must match) or EXR (R, G and B
// channels required; clamped to [0, 1]). Throws IoError naming the file.
Rgba8Image load_weather_image(const std::filesystem::path& path);

}  // namespace nimbus
