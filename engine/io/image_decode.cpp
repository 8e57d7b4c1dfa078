#include "io/image_decode.h"

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfRgbaFile.h>
#include <stb_image.h>

#include <algorithm>
#include <span>

#include "io/png_chunks.h"

namespace nimbus {
namespace fs = std::filesystem;

std::string size_text(uint64_t width, uint64_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

DecodedPng decode_png(const InputFile& file, int channels, const ImageSizeCheck& check_size) {
  const std::string bytes = file.read_all();
  const std::span<const uint8_t> data(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  const PngHeader header = check_png_chunks(data, file.name());
  check_size(header.width, header.height);
  int w = 0, h = 0, n = 0;
  unsigned char* pixels =
      stbi_load_from_memory(data.data(), static_cast<int>(data.size()), &w, &h, &n, channels);
  if (!pixels) throw IoError("cannot read " + file.name() + ": " + stbi_failure_reason());
  DecodedPng out;
  out.width = static_cast<uint32_t>(w);
  out.height = static_cast<uint32_t>(h);
  out.bytes.assign(pixels, pixels + size_t(w) * size_t(h) * size_t(channels));
  stbi_image_free(pixels);
  return out;
}

DecodedExr decode_exr(const InputFile& file, const fs::path& path, const ImageSizeCheck& check_size,
                      const std::string& needs_rgb) {
  const std::string name = file.name();
  try {
    Imf::RgbaInputFile exr(path.c_str());  // reads the header only
    if (!needs_rgb.empty()) {
      std::string missing;
      for (const char* channel : {"R", "G", "B"})
        if (!exr.header().channels().findChannel(channel))
          missing += std::string(missing.empty() ? "" : ", ") + channel;
      if (!missing.empty()) throw IoError(name + " has no " + missing + " channel; " + needs_rgb);
    }
    const Imath::Box2i box = exr.dataWindow();
    const int64_t w = int64_t(box.max.x) - box.min.x + 1, h = int64_t(box.max.y) - box.min.y + 1;
    check_size(uint64_t(std::max<int64_t>(w, 0)), uint64_t(std::max<int64_t>(h, 0)));
    DecodedExr out;
    out.width = static_cast<uint32_t>(w);
    out.height = static_cast<uint32_t>(h);
    out.pixels.resize(size_t(w) * size_t(h));
    // OpenEXR addresses pixel (x, y) at base + x + y * w, so base is the buffer moved back by the
    // data window's origin; in integers, as the window may lie far from 0 (no pointer overflow).
    const uintptr_t origin =
        uintptr_t(int64_t(box.min.x) + int64_t(box.min.y) * w) * sizeof(Imf::Rgba);
    exr.setFrameBuffer(
        reinterpret_cast<Imf::Rgba*>(reinterpret_cast<uintptr_t>(out.pixels.data()) - origin), 1,
        size_t(w));
    exr.readPixels(box.min.y, box.max.y);
    return out;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError("cannot read " + name + ": " + e.what());
  }
}

}  // namespace nimbus
