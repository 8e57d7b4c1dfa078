// A PNG file's chunk structure, checked before the image is decoded: stb_image ignores chunk
// CRCs (a flipped byte decodes to a different picture without a word) and takes the size from
// the header only as it decodes.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace nimbus {

struct PngHeader {
  uint32_t width = 0, height = 0;  // from IHDR
};

// Checks the signature, that IHDR comes first and is 13 bytes, that every chunk fits in the file
// and its CRC-32 matches, and that IEND is reached. Throws IoError beginning with `name`
// ("weather image 'w.png'") otherwise.
PngHeader check_png_chunks(std::span<const uint8_t> file, const std::string& name);

}  // namespace nimbus
