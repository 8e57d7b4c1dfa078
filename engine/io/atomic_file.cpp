#include "io/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "vk/fault_injection.h"

namespace nimbus {
namespace fs = std::filesystem;

namespace {

// One registered temporary. `live` is set after the path is complete and cleared before the slot
// is reused, so the signal handler never reads a half-written path. Lock-free atomics are
// async-signal-safe; the tests assert they are lock-free here.
struct TemporarySlot {
  std::atomic<bool> taken{false};  // owned by a writer (claimed with exchange)
  std::atomic<bool> live{false};   // `path` is complete: the handler may unlink it
  char path[PATH_MAX];
};
static_assert(std::atomic<bool>::is_always_lock_free);

TemporarySlot g_slots[k_live_temporaries];

extern "C" void remove_temporaries_and_exit(int signal_number) {
  for (TemporarySlot& slot : g_slots)
    if (slot.live.load()) ::unlink(slot.path);
  ::_exit(128 + signal_number);
}

}  // namespace

int register_temporary(const fs::path& path) {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return -1;
  for (int i = 0; i < k_live_temporaries; ++i) {
    if (g_slots[i].taken.exchange(true)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].live.store(true);
    return i;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  g_slots[slot].live.store(false);
  g_slots[slot].taken.store(false);
}

int live_temporaries() {
  int n = 0;
  for (const TemporarySlot& slot : g_slots) n += slot.live.load() ? 1 : 0;
  return n;
}

void install_signal_cleanup() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_exit;
  sigemptyset(&action.sa_mask);
  // Both signals blocked while the handler runs, so a second one cannot cut the cleanup short.
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

fs::path temporary_path_for(const fs::path& path) {
  fs::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid());
  return temp;
}

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  const fs::path temp = temporary_path_for(path);
  // Registered before the file exists: a signal in between finds nothing to unlink, harmlessly.
  const int slot = register_temporary(temp);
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
    unregister_temporary(slot);
    throw;
  }
  unregister_temporary(slot);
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

void check_folder_writable(const fs::path& folder) {
  const fs::path dir = folder.empty() ? fs::path(".") : folder;
  const fs::path probe = dir / (".nimbus-write-check-" + std::to_string(::getpid()));
  const int slot = register_temporary(probe);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  const int error = errno;
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
  unregister_temporary(slot);
  if (fd < 0 && error != EEXIST)  // EEXIST: a file was created there before, so it is writable
    throw IoError("output folder '" + dir.string() + "' is not writable: " + std::strerror(error));
}

void check_output_folder(const fs::path& folder) {
  const fs::path dir = folder.empty() ? fs::path(".") : folder;
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw IoError("output folder '" + dir.string() + "' is a file, not a folder");
  if (ec && ec != std::errc::no_such_file_or_directory)  // a file on the way, a symlink loop
    throw IoError("output folder '" + dir.string() + "' cannot be used: " + ec.message());
  if (!fs::is_directory(status))
    throw IoError("output folder '" + dir.string() + "' does not exist");
  check_folder_writable(dir);
}

void check_output_file_path(const fs::path& path) {
  check_output_folder(path.parent_path());
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError("output '" + path.string() + "' is a folder");
}

}  // namespace nimbus
