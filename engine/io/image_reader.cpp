#include "io/image_reader.h"

#include "io/image_decode.h"
#include "io/input_file.h"

namespace nimbus {
namespace fs = std::filesystem;

namespace {
// Nimbus renders at most 16384 a side; a larger picture is refused from its header.
constexpr uint32_t k_max_compare_side = 16384;
// An uncompressed 16384x16384 RGBA half EXR is 2 GiB; anything bigger is not a Nimbus frame.
constexpr uint64_t k_max_compare_file_bytes = uint64_t(2) << 30;

ImageSizeCheck compare_size_check(const std::string& name) {
  return [name](uint64_t w, uint64_t h) {
    if (w == 0 || h == 0) throw IoError(name + " is empty (" + size_text(w, h) + ")");
    if (w > k_max_compare_side || h > k_max_compare_side)
      throw IoError(name + " is " + size_text(w, h) + "; pictures to compare are at most " +
                    size_text(k_max_compare_side, k_max_compare_side));
  };
}
}  // namespace

RgbImage read_rgb_image(const fs::path& path) {
  auto format = image_format_for(path);
  if (!format) throw IoError("'" + path.string() + "' is neither .png nor .exr");
  InputFile file(path, "image", k_max_compare_file_bytes);
  RgbImage out;
  out.format = *format;
  if (*format == ImageFileFormat::Png) {
    const DecodedPng png = decode_png(file, 3, compare_size_check(file.name()));
    out.width = png.width;
    out.height = png.height;
    out.rgb.resize(png.bytes.size());
    for (size_t i = 0; i < png.bytes.size(); ++i) out.rgb[i] = png.bytes[i] / 255.0f;
  } else {
    const DecodedExr exr = decode_exr(file, path, compare_size_check(file.name()),
                                      "a picture to compare needs R, G and B");
    out.width = exr.width;
    out.height = exr.height;
    out.rgb.resize(exr.pixels.size() * 3);
    for (size_t i = 0; i < exr.pixels.size(); ++i) {
      out.rgb[3 * i + 0] = exr.pixels[i].r;
      out.rgb[3 * i + 1] = exr.pixels[i].g;
      out.rgb[3 * i + 2] = exr.pixels[i].b;
    }
  }
  return out;
}

}  // namespace nimbus
