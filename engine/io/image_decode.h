// Decoding the PNG and EXR images a user hands Nimbus (weather maps, pictures to compare) without
// trusting them: the size comes from the header and is checked before any pixel is decoded, a
// PNG's chunks must all pass their CRC first, an EXR's data window may lie anywhere (no pointer
// arithmetic on it), and every failure is one IoError line naming the file.
#pragma once

#include <ImfRgba.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/input_file.h"

namespace nimbus {

// Called with the image's size from its header, before decoding; throws IoError to refuse it.
using ImageSizeCheck = std::function<void(uint64_t width, uint64_t height)>;

struct DecodedPng {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> bytes;  // `channels` 8-bit values a pixel, rows top to bottom
};
// 8- or 16-bit PNG (16-bit is reduced to 8) as `channels` (1 to 4) bytes a pixel.
DecodedPng decode_png(const InputFile& file, int channels, const ImageSizeCheck& check_size);

struct DecodedExr {
  uint32_t width = 0, height = 0;
  std::vector<Imf::Rgba> pixels;  // rows top to bottom
};
// An EXR's RGBA as half floats. `needs_rgb`, when not empty, says why R, G and B must all be
// there ("a weather map needs R (coverage), G (precipitation) and B (type)"); a missing one is
// then refused by name instead of being read as 0.
DecodedExr decode_exr(const InputFile& file, const std::filesystem::path& path,
                      const ImageSizeCheck& check_size, const std::string& needs_rgb);

// "WxH", for size messages.
std::string size_text(uint64_t width, uint64_t height);

}  // namespace nimbus
