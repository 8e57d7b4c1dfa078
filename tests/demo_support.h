// What the tests of the windowed demo share: running it under Xvfb (validation on), its
// screenshots, and a folder for their files.
#pragma once

#include <stb_image.h>

#include <filesystem>
#include <string>
#include <vector>

#include "run_command.h"

namespace demo_support {
namespace fs = std::filesystem;

// `nimbus demo --validation ARGS` under a fresh Xvfb; the exit code, and stdout and stderr in
// `output`.
inline int run(const std::string& command, std::string* output) {
  CommandResult r = run_command_retrying_xvfb(command);
  *output = r.output;
  return r.exit_code;
}

inline std::string demo(const std::string& args) {
  return "xvfb-run -a -s '-screen 0 1280x720x24' " + std::string(NIMBUS_BINARY) +
         " demo --validation " + args;
}

inline std::vector<uint8_t> load(const fs::path& p, int& w, int& h) {
  int n;
  unsigned char* data = stbi_load(p.c_str(), &w, &h, &n, 4);
  if (!data) return {};
  std::vector<uint8_t> out(data, data + size_t(w) * h * 4);
  stbi_image_free(data);
  return out;
}

// The test output folder `name` (made if missing).
inline fs::path dir(const std::string& name = "demo") {
  fs::path d = fs::path(NIMBUS_TEST_OUTPUT_DIR) / name;
  fs::create_directories(d);
  return d;
}

}  // namespace demo_support
