// What a profiling run measured: the input of the per-pass table, the CSV and the Chrome trace
// (capture_files.h), filled by the renderer's profile().
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "shared/gpu_params.h"
#include "timing/pass_timer.h"

namespace nimbus {

// Device memory of a built frame graph, in bytes, by kind of resource (graph/render_graph.h).
struct MemoryFigures {
  VkDeviceSize transient = 0;            // transient images and buffers, with aliasing
  VkDeviceSize transient_unaliased = 0;  // ... if every transient had its own memory
  VkDeviceSize history = 0;              // both images of every history resource
  VkDeviceSize persistent = 0;           // noise volumes, weather map (kept across graphs)
  VkDeviceSize host = 0;                 // host-visible staging and readback buffers
  VkDeviceSize total() const { return transient + history + persistent + host; }
};

struct ProfileResult {
  std::vector<FrameTiming> frames;  // the measured frames (after warm-up), GPU and CPU per pass
  std::vector<double> wall_ms;      // per measured frame: submission to fence, on the host
  gpu::CloudCounters counters{};    // work of the last frame's cloud pass
  MemoryFigures memory;             // every kind of memory the frame's graph holds
  std::string device, driver;
};

}  // namespace nimbus
