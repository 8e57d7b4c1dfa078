// What a frame asks of the device, checked against what the device can address before any GPU
// work: the image sizes, the workgroups of every dispatch, single allocations and buffers, and
// the memory the whole frame holds at once against the device's heaps. A frame that fails is
// refused with one line naming the limit and both numbers (`nimbus` exits 2), so that every
// size the command line accepts either renders or is refused up front; without the check some
// sizes ran for a minute and then crashed inside the driver (see docs/reliability.md).
//
// The arithmetic is GPU-free (device_limits(Context) only reads properties): the unit test
// checks it with made-up limits, and `render`, `profile`, `bench` and `demo` all go through
// Renderer::check_limits.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "graph/plan.h"
#include "graph/render_graph.h"

namespace nimbus {

class Context;

// The frame does not fit the device; the message names the limit and the numbers.
class FrameLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DeviceLimits {
  std::string device;                        // its name, for messages
  uint32_t max_image_2d = 0;                 // maxImageDimension2D
  uint32_t max_image_3d = 0;                 // maxImageDimension3D
  std::array<uint32_t, 3> max_workgroups{};  // maxComputeWorkGroupCount
  VkDeviceSize max_allocation = 0;           // maxMemoryAllocationSize (one VkDeviceMemory)
  VkDeviceSize max_buffer = 0;               // maxBufferSize
  // The heap device-local memory comes from, and the one host-visible (readback, staging)
  // memory comes from; the same heap on integrated GPUs and CPU drivers, which then holds both.
  VkDeviceSize device_heap = 0;
  VkDeviceSize host_heap = 0;
  bool shared_heap = false;
};

// The limits of the context's device (properties only: nothing is created).
DeviceLimits device_limits(const Context& context);

struct DispatchNeed {
  std::string pass;
  std::array<uint64_t, 3> groups{};
};

struct FrameNeeds {
  std::vector<ResourceDecl> images;  // every image the graph creates or keeps (not imports)
  std::vector<DispatchNeed> dispatches;
  VkDeviceSize device_bytes = 0;  // persistent + both images of each history + transient peak
  VkDeviceSize host_bytes = 0;    // imported buffers: staging and readback
  VkDeviceSize largest_allocation = 0;
  std::string largest_allocation_name;
  VkDeviceSize largest_buffer = 0;
  std::string largest_buffer_name;
};

// Workgroup size of the passes' shaders: NIMBUS_TILE (8) a side for 2D images, 4 for 3D volumes
// (noise bake and mips). Every pass dispatches one invocation per texel of what it writes.
uint64_t workgroups_for(uint32_t extent, bool volume);

// Bytes of device memory an image resource of the graph takes.
using ImageBytes = std::function<VkDeviceSize(uint32_t resource)>;

// What `graph` needs, planned as FrameRunner::build would (aliasing as given). `image_bytes`
// gives each image's size; without it the packed size (estimate_bytes), for the GPU-free tests.
// Renderer::check_limits asks the device (image_memory_bytes), which pads: llvmpipe, for one,
// rounds both sides up to 64 texels.
FrameNeeds frame_needs(const RenderGraph& graph, bool aliasing, const ImageBytes& image_bytes = {});

// The device's size for every image of `graph`, created as GpuGraph creates it (its usage from
// the graph), asked without creating anything.
ImageBytes image_memory_bytes(const Context& context, const RenderGraph& graph);

// The first limit `needs` breaks, as one line ("the frame needs 9.10 GiB of device memory, the
// device's largest heap has 7.80 GiB"), or nullopt when it fits.
std::optional<std::string> frame_limit_violation(const FrameNeeds& needs,
                                                 const DeviceLimits& limits);

// "1.50 GiB", "12.0 MiB": sizes in messages.
std::string limit_bytes_text(VkDeviceSize bytes);

}  // namespace nimbus
