#include "io/png_chunks.h"

#include <zlib.h>

#include <cstring>

#include "io/atomic_file.h"

namespace nimbus {

namespace {

constexpr uint8_t k_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

uint32_t big_endian_u32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// A chunk type as text for messages: four letters in a valid file, escaped otherwise.
std::string chunk_name(const uint8_t* type) {
  std::string out;
  for (int i = 0; i < 4; ++i) {
    const bool letter = (type[i] >= 'A' && type[i] <= 'Z') || (type[i] >= 'a' && type[i] <= 'z');
    if (letter) {
      out += char(type[i]);
    } else {
      static const char hex[] = "0123456789abcdef";
      out += std::string("\\x") + hex[type[i] >> 4] + hex[type[i] & 15];
    }
  }
  return out;
}

}  // namespace

PngHeader check_png_chunks(std::span<const uint8_t> file, const std::string& name) {
  if (file.size() < sizeof k_signature || std::memcmp(file.data(), k_signature, 8) != 0)
    throw IoError(name + " is not a PNG file");
  PngHeader header;
  size_t at = sizeof k_signature;
  for (int index = 0;; ++index) {
    // length(4) type(4) data(length) crc(4)
    if (file.size() - at < 12) throw IoError(name + " is truncated: it ends before its IEND chunk");
    const uint32_t length = big_endian_u32(&file[at]);
    const uint8_t* type = &file[at + 4];
    if (length > file.size() - at - 12)
      throw IoError(name + " is truncated: chunk " + chunk_name(type) + " runs past the end");
    const uint32_t stored = big_endian_u32(&file[at + 8 + length]);
    const uint32_t computed = static_cast<uint32_t>(crc32(0, type, 4 + length));
    if (stored != computed)
      throw IoError(name + " is damaged: chunk " + chunk_name(type) + " fails its CRC check");
    const bool ihdr = std::memcmp(type, "IHDR", 4) == 0;
    if (index == 0 && (!ihdr || length != 13))
      throw IoError(name + " is not a valid PNG file: it does not begin with a 13-byte IHDR");
    if (ihdr) {
      header.width = big_endian_u32(&file[at + 8]);
      header.height = big_endian_u32(&file[at + 12]);
    }
    if (std::memcmp(type, "IEND", 4) == 0) return header;
    at += 12 + size_t(length);
  }
}

}  // namespace nimbus
