// What a profiling run measured: the input of the per-pass table, the CSV and the Chrome trace
// (capture_files.h), filled by the renderer's profile().
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "shared/gpu_params.h"
#include "timing/pass_timer.h"

namespace nimbus {

struct ProfileResult {
  std::vector<FrameTiming> frames;   // the measured frames (after warm-up), GPU and CPU per pass
  std::vector<double> wall_ms;       // per measured frame: submission to fence, on the host
  gpu::CloudCounters counters{};     // work of the last frame's cloud pass
  VkDeviceSize transient_bytes = 0;  // transient image memory with aliasing
  VkDeviceSize transient_bytes_unaliased = 0;  // ... and without
  std::string device, driver;
};

}  // namespace nimbus
