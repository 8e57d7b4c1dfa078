#include "io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "vk/fault_injection.h"

namespace nimbus {
namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  fs::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid());
  try {
    write(temp);
    // NIMBUS_FAULT=write:N: the disk fills up as the Nth file's last bytes go out.
    if (fault::should_fail(fault::Site::Write))
      throw IoError("cannot write " + path.string() + ": " + std::strerror(ENOSPC));
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec)
      throw IoError("cannot rename " + temp.string() + " to " + path.string() + ": " +
                    ec.message());
  } catch (...) {
    std::error_code ignore;
    fs::remove(temp, ignore);
    throw;
  }
}

void write_file_atomically(const fs::path& path, std::span<const uint8_t> bytes) {
  write_atomically(path, [&](const fs::path& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) throw IoError("cannot create " + temp.string() + ": " + std::strerror(errno));
    size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
    bool ok = written == bytes.size() && std::fflush(f) == 0;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
  });
}

}  // namespace nimbus
