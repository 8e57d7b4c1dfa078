// Reading a rendered picture back for comparison (`nimbus compare`): an EXR as its linear RGB,
// a PNG as its sRGB-encoded RGB in [0, 1]. Alpha is dropped: Nimbus's frames are opaque.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_writer.h"

namespace nimbus {

struct RgbImage {
  uint32_t width = 0, height = 0;
  std::vector<float> rgb;  // 3 floats a pixel, rows top to bottom
  ImageFileFormat format = ImageFileFormat::Png;
  // Exr: linear radiance as written (half floats); Png: sRGB-encoded bytes / 255.
  bool linear() const { return format == ImageFileFormat::Exr; }
};

// Throws IoError naming the file: unknown extension, missing, not a regular file, damaged (a PNG
// chunk CRC), unreadable, empty, larger than 16384 a side, or an EXR without R, G or B.
RgbImage read_rgb_image(const std::filesystem::path& path);

}  // namespace nimbus
