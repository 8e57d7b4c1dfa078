// Reading the files a user hands Nimbus (scenes, noise volumes, weather images) without trusting
// them: only a regular file is opened (a FIFO would block, a device such as /dev/zero would never
// end), its size is checked before anything is read, and every failure is one IoError line that
// names the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "io/atomic_file.h"

namespace nimbus {

// An open regular file. `what` names it in messages ("scene file", "noise file").
class InputFile {
 public:
  // Throws IoError when `path` is missing, unreadable, a folder, not a regular file (FIFO,
  // device, socket), a symlink loop, or larger than `max_bytes`.
  InputFile(const std::filesystem::path& path, std::string what, uint64_t max_bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  uint64_t size() const { return size_; }
  // Fills `out` from byte `offset`; throws IoError if the file ends first (it shrank).
  void read(uint64_t offset, std::span<uint8_t> out) const;
  // The whole file (at most max_bytes, as checked when opened).
  std::string read_all() const;

  // The start of every message about this file: "scene file 'a.json'".
  std::string name() const;

 private:
  std::filesystem::path path_;
  std::string what_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

// "1048576 bytes (1 MiB)", for size messages.
std::string describe_bytes(uint64_t bytes);

}  // namespace nimbus
