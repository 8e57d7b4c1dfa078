// The path-traced reference's image file: OpenEXR with 32-bit float R, G, B, A (the mean
// radiance, and the fraction of paths that hit cloud), its sample count and what it is a
// reference of in the header, so `nimbus reference --resume` can add samples to it.
// `nimbus compare` reads it as any EXR.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/atomic_file.h"

namespace nimbus {

struct ReferenceImage {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // 4 floats a pixel, rows top to bottom
  uint32_t spp = 0;         // samples a pixel the mean is over
  // What the samples are of: the scene, size and bounce limit (the command's fingerprint).
  std::string fingerprint;
};

// Header attribute names.
inline constexpr const char* k_reference_spp_attribute = "nimbusReferenceSpp";
inline constexpr const char* k_reference_fingerprint_attribute = "nimbusReferenceOf";

// Written atomically (temporary file, then rename). Throws IoError.
void write_reference_exr(const std::filesystem::path& path, const ReferenceImage& image);

// Throws IoError naming the file: missing, unreadable, not an EXR, or an EXR without the
// reference's sample count (an image `nimbus render` wrote cannot be resumed).
ReferenceImage read_reference_exr(const std::filesystem::path& path);

}  // namespace nimbus
