// "frame 3 of 8, 1.2 s elapsed, ~2.0 s left" on one terminal line, for long runs; silent when
// stderr is not a terminal (CI logs, pipes).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace nimbus {

class Progress {
 public:
  explicit Progress(std::string what = "frame")
      : what_(std::move(what)), tty_(::isatty(STDERR_FILENO)) {}
  void operator()(uint32_t done, uint32_t total) {
    if (!tty_ || total < 2) return;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double left = elapsed / done * (total - done);
    std::fprintf(stderr, "\r%s %u of %u, %.1f s elapsed, ~%.1f s left   ", what_.c_str(), done,
                 total, elapsed, left);
    if (done == total) std::fprintf(stderr, "\n");
  }

 private:
  std::string what_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace nimbus
