#include "io/image_reader.h"

#include <ImfRgbaFile.h>
#include <stb_image.h>

namespace nimbus {
namespace fs = std::filesystem;

RgbImage read_rgb_image(const fs::path& path) {
  auto format = image_format_for(path);
  if (!format) throw IoError("'" + path.string() + "' is neither .png nor .exr");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw IoError("cannot open '" + path.string() + "'");
  RgbImage out;
  out.format = *format;
  if (*format == ImageFileFormat::Png) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
    if (!data) throw IoError("cannot read '" + path.string() + "': " + stbi_failure_reason());
    out.width = static_cast<uint32_t>(w);
    out.height = static_cast<uint32_t>(h);
    out.rgb.resize(size_t(w) * h * 3);
    for (size_t i = 0; i < out.rgb.size(); ++i) out.rgb[i] = data[i] / 255.0f;
    stbi_image_free(data);
  } else {
    try {
      Imf::RgbaInputFile file(path.c_str());
      Imath::Box2i box = file.dataWindow();
      const int w = box.max.x - box.min.x + 1, h = box.max.y - box.min.y + 1;
      if (w <= 0 || h <= 0 || w > 16384 || h > 16384) throw IoError("bad size");
      std::vector<Imf::Rgba> px(size_t(w) * h);
      file.setFrameBuffer(px.data() - box.min.x - size_t(box.min.y) * w, 1, w);
      file.readPixels(box.min.y, box.max.y);
      out.width = static_cast<uint32_t>(w);
      out.height = static_cast<uint32_t>(h);
      out.rgb.resize(px.size() * 3);
      for (size_t i = 0; i < px.size(); ++i) {
        out.rgb[3 * i + 0] = px[i].r;
        out.rgb[3 * i + 1] = px[i].g;
        out.rgb[3 * i + 2] = px[i].b;
      }
    } catch (const std::exception& e) {
      throw IoError("cannot read '" + path.string() + "': " + e.what());
    }
  }
  if (out.width == 0 || out.height == 0) throw IoError("'" + path.string() + "' is empty");
  return out;
}

}  // namespace nimbus
