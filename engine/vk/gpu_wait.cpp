#include "vk/gpu_wait.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "vk/env_switch.h"

namespace nimbus {

GpuWaitPolicy parse_gpu_wait_policy(const char* timeout_s) {
  GpuWaitPolicy policy;
  if (!timeout_s || !*timeout_s) return policy;
  char* end = nullptr;
  const double seconds = std::strtod(timeout_s, &end);
  // strtod takes "inf", "nan" and hex floats; a limit is a plain positive number of seconds.
  const bool plain = std::strspn(timeout_s, "0123456789.eE+-") == std::strlen(timeout_s);
  if (!plain || end == timeout_s || *end != '\0' || !std::isfinite(seconds) || seconds <= 0 ||
      seconds > 1e6)
    throw EnvSwitchError("NIMBUS_GPU_TIMEOUT_S='" + shown_env_value(timeout_s) +
                         "' is not a time limit: give seconds, more than 0 and at most 1e6, or "
                         "leave it unset for no limit");
  policy.limit_s = seconds;
  return policy;
}

const GpuWaitPolicy& gpu_wait_policy() {
  static const GpuWaitPolicy policy = parse_gpu_wait_policy(std::getenv("NIMBUS_GPU_TIMEOUT_S"));
  return policy;
}

std::string gpu_wait_note(const std::string& what, double waited_s) {
  return "note: the GPU is still working on " + what + " (" +
         std::to_string(static_cast<long long>(waited_s)) +
         " s so far; no time limit is set, NIMBUS_GPU_TIMEOUT_S sets one)";
}

}  // namespace nimbus
