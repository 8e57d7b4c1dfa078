// The subcommands of the `nimbus` executable. Exit codes: 0 success, 1 runtime failure (GPU,
// driver, disk), 2 bad input (flags, scene, output path), 3 the validation layer reported
// messages (the output is still written).
#pragma once

#include <cstdint>
#include <string>

namespace nimbus {

constexpr int k_exit_ok = 0;
constexpr int k_exit_failure = 1;
constexpr int k_exit_bad_input = 2;
constexpr int k_exit_validation = 3;

// Thrown for bad user input after flag parsing (scene, paths); main prints it and exits 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GpuOptions {
  bool validation = false;
  std::string device;
};

struct RenderOptions {
  GpuOptions gpu;
  std::string scene;  // empty: the embedded default
  uint32_t width = 1280;
  uint32_t height = 720;
  uint32_t frames = 8;
  std::string out = "nimbus.png";
  bool no_aliasing = false;
  bool print_plan = false;
};

int run_render(const RenderOptions& options);
int run_devices(const GpuOptions& options);

}  // namespace nimbus
