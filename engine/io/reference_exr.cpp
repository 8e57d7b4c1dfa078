#include "io/reference_exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

namespace nimbus {
namespace fs = std::filesystem;
namespace {

constexpr const char* k_channels[4] = {"R", "G", "B", "A"};

Imf::FrameBuffer frame_buffer(float* rgba, uint32_t width, int min_x, int min_y) {
  Imf::FrameBuffer fb;
  const size_t x_stride = 4 * sizeof(float), y_stride = x_stride * width;
  char* base = reinterpret_cast<char*>(rgba) - ptrdiff_t(min_x) * ptrdiff_t(x_stride) -
               ptrdiff_t(min_y) * ptrdiff_t(y_stride);
  for (int c = 0; c < 4; ++c)
    fb.insert(k_channels[c],
              Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride, 1, 1, 0.0));
  return fb;
}

}  // namespace

void write_reference_exr(const fs::path& path, const ReferenceImage& image) {
  if (image.rgba.size() != size_t(image.width) * image.height * 4)
    throw IoError("internal: reference pixel count does not match " + std::to_string(image.width) +
                  "x" + std::to_string(image.height));
  write_atomically(path, [&](const fs::path& temp) {
    try {
      Imf::Header header(static_cast<int>(image.width), static_cast<int>(image.height));
      header.compression() = Imf::ZIP_COMPRESSION;
      for (const char* c : k_channels) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
      header.insert(k_reference_spp_attribute, Imf::IntAttribute(static_cast<int>(image.spp)));
      header.insert(k_reference_fingerprint_attribute, Imf::StringAttribute(image.fingerprint));
      Imf::OutputFile file(temp.c_str(), header);
      std::vector<float> pixels = image.rgba;  // Slice takes a non-const pointer
      file.setFrameBuffer(frame_buffer(pixels.data(), image.width, 0, 0));
      file.writePixels(static_cast<int>(image.height));
    } catch (const std::exception& e) {
      throw IoError("cannot write " + path.string() + ": " + e.what());
    }
  });
}

ReferenceImage read_reference_exr(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw IoError("cannot open '" + path.string() + "'");
  ReferenceImage out;
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const auto* spp = header.findTypedAttribute<Imf::IntAttribute>(k_reference_spp_attribute);
    const auto* of =
        header.findTypedAttribute<Imf::StringAttribute>(k_reference_fingerprint_attribute);
    if (!spp || !of || spp->value() <= 0)
      throw IoError("'" + path.string() +
                    "' holds no reference sample count (only `nimbus reference` output resumes)");
    const Imath::Box2i box = header.dataWindow();
    const int w = box.max.x - box.min.x + 1, h = box.max.y - box.min.y + 1;
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
      throw IoError("'" + path.string() + "' has a bad size");
    out.width = static_cast<uint32_t>(w);
    out.height = static_cast<uint32_t>(h);
    out.spp = static_cast<uint32_t>(spp->value());
    out.fingerprint = of->value();
    out.rgba.assign(size_t(w) * h * 4, 0.0f);
    file.setFrameBuffer(frame_buffer(out.rgba.data(), out.width, box.min.x, box.min.y));
    file.readPixels(box.min.y, box.max.y);
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError("cannot read '" + path.string() + "': " + e.what());
  }
  return out;
}

}  // namespace nimbus
