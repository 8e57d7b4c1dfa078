// Writing frames to disk. Every writer goes through a temporary file in the destination folder
// and renames it into place, so a crash or a full disk never leaves a truncated image under the
// requested name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "io/atomic_file.h"

namespace nimbus {

enum class ImageFileFormat { Png, Exr };

// By extension, case-insensitive: .png or .exr; nullopt otherwise.
std::optional<ImageFileFormat> image_format_for(const std::filesystem::path& path);

// Checks that `path` can be written as an image: a file name with a known extension, in an
// existing folder that a file can be created in, not itself a folder. Throws IoError naming the
// problem. Called before any rendering starts.
ImageFileFormat check_output_path(const std::filesystem::path& path);

// Linear HDR as half-float RGBA (OpenEXR, ZIP compression). `rgba_half` holds 4 halves a pixel.
void write_exr(const std::filesystem::path& path, uint32_t width, uint32_t height,
               std::span<const uint16_t> rgba_half);

// 8-bit RGBA, already sRGB-encoded; the file carries an sRGB chunk saying so.
void write_png(const std::filesystem::path& path, uint32_t width, uint32_t height,
               std::span<const uint8_t> rgba);

}  // namespace nimbus
