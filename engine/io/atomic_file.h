// Writing files so that a crash never leaves a truncated one under the final name: write to a
// temporary file in the same folder, then rename it into place. The temporaries being written
// are registered, so that SIGINT and SIGTERM (install_signal_cleanup) remove them too.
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

// Calls write(temporary_path), then renames; removes the temporary if anything throws, and if
// SIGINT or SIGTERM arrives meanwhile (once install_signal_cleanup has run).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes `bytes` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, std::span<const uint8_t> bytes);

// The temporary write_atomically uses for `path`: "<path>.tmp-<pid>".
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Throws IoError unless a file can be created in `folder` (tried with a probe file that is
// removed at once: permissions alone do not tell, root may write anywhere but a read-only or
// virtual file system).
void check_folder_writable(const std::filesystem::path& folder);

// Throws IoError unless `folder` ("" is ".") exists, is a folder (not a file, not behind a file
// or a symlink loop) and takes new files (check_folder_writable).
void check_output_folder(const std::filesystem::path& folder);

// Throws IoError unless a file can be written at `path`: its folder passes check_output_folder
// and `path` is not itself a folder.
void check_output_file_path(const std::filesystem::path& path);

// Installs handlers for SIGINT and SIGTERM that remove every temporary being written and exit
// with 128 + the signal (130, 143), as a shell reports a process the signal killed. The handler
// only calls unlink() on paths registered beforehand and _exit(), both async-signal-safe.
void install_signal_cleanup();

// The registry the handler reads: at most k_live_temporaries paths at once (a write registers
// its temporary for its duration). Exposed for the tests.
constexpr int k_live_temporaries = 16;
// Registers `path`; returns its slot, or -1 when all slots are taken or the path is too long
// (then the temporary is still removed on errors, only not on a signal).
int register_temporary(const std::filesystem::path& path);
void unregister_temporary(int slot);
// Temporaries registered now.
int live_temporaries();

}  // namespace nimbus
