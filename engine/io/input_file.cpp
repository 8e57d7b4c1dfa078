#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace nimbus {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

}  // namespace

std::string describe_bytes(uint64_t bytes) {
  std::string out = std::to_string(bytes) + " bytes";
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0)
    out += " (" + std::to_string(bytes >> 20) + " MiB)";
  return out;
}

InputFile::InputFile(const std::filesystem::path& path, std::string what, uint64_t max_bytes)
    : path_(path), what_(std::move(what)) {
  if (path_.empty()) throw IoError(what_ + ": the path is empty");
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd_ < 0) {
    const int err = errno;
    throw IoError("cannot open " + name() + ": " + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    throw IoError("cannot read " + name() + ": " + std::strerror(err));
  }
  std::string problem;
  if (S_ISDIR(st.st_mode))
    problem = name() + " is a folder";
  else if (!S_ISREG(st.st_mode))
    problem = name() + " is " + kind_of(st.st_mode) + ", not a regular file";
  else if (uint64_t(st.st_size) > max_bytes)
    problem = name() + " is " + describe_bytes(uint64_t(st.st_size)) + "; at most " +
              describe_bytes(max_bytes);
  if (!problem.empty()) {
    ::close(fd_);
    throw IoError(problem);
  }
  size_ = uint64_t(st.st_size);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::string InputFile::name() const {
  return what_ + " '" + path_.string() + "'";
}

void InputFile::read(uint64_t offset, std::span<uint8_t> out) const {
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, off_t(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      throw IoError("cannot read " + name() + ": " + std::strerror(err));
    }
    if (n == 0) throw IoError(name() + " ended early: it changed while being read");
    done += size_t(n);
  }
}

std::string InputFile::read_all() const {
  std::string bytes(size_, '\0');
  read(0, std::span(reinterpret_cast<uint8_t*>(bytes.data()), bytes.size()));
  return bytes;
}

}  // namespace nimbus
