// Writing files so that a crash never leaves a truncated one under the final name: write to a
// temporary file in the same folder, then rename it into place.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>

namespace nimbus {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Calls write(temporary_path), then renames; removes the temporary if anything throws.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes `bytes` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, std::span<const uint8_t> bytes);

}  // namespace nimbus
