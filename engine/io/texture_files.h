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

// Noise volume file: magic "NIMBUSNV", then little-endian uint32 version (1), width, height,
// depth, mip levels, VkFormat, then packed_mip_chain_bytes() of texel data.
void save_noise_file(const std::filesystem::path& path, const ImageDesc& desc,
                     std::span<const uint8_t> texels);
// Throws IoError when the file is missing, not a noise file, of another size or format than
// `expected`, or truncated.
std::vector<uint8_t> load_noise_file(const std::filesystem::path& path, const ImageDesc& expected);

struct Rgba8Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGBA, 4 bytes a pixel
};

// A weather map from PNG (8- or 16-bit) or EXR (clamped to [0, 1]); at most 4096 a side.
Rgba8Image load_weather_image(const std::filesystem::path& path);

}  // namespace nimbus
