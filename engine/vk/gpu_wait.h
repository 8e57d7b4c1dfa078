// How long Nimbus waits for the GPU to finish a submission, and what it says meanwhile.
//
// There is no limit by default. A large frame on a CPU device is real work, not a hang (lavapipe
// on two cores: a 1280x720 frame takes about a second, a 7000x7000 one minutes), and a GPU that
// really hangs is the driver's to report: the kernel's watchdog resets it and the wait returns
// VK_ERROR_DEVICE_LOST. NIMBUS_GPU_TIMEOUT_S sets a limit for those who want one (scripts, CI).
// A wait that runs long says so on stderr, so a big render is visibly alive.
#pragma once

#include <string>

namespace nimbus {

struct GpuWaitPolicy {
  double limit_s = 0;        // 0: wait as long as the GPU works
  double first_note_s = 10;  // the first "still working" note on stderr
  double note_every_s = 30;  // and another after each of these
};

// NIMBUS_GPU_TIMEOUT_S's value as a policy: unset or empty is no limit; a number of seconds,
// greater than 0 and at most 1e6 (11.6 days), is the limit. Anything else throws EnvSwitchError
// (exit 2) naming the variable and its value.
GpuWaitPolicy parse_gpu_wait_policy(const char* timeout_s);

// The process's policy, read from the environment once. main() reads it before any GPU work, so
// a bad value is refused up front.
const GpuWaitPolicy& gpu_wait_policy();

// The note printed once `waited_s` seconds have passed waiting for `what`.
std::string gpu_wait_note(const std::string& what, double waited_s);

}  // namespace nimbus
