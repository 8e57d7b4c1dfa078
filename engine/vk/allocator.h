// Device memory allocation, written by hand because Debian has no VMA.
//
// Every allocation is one VkDeviceMemory: Nimbus holds few, large resources (noise volumes,
// full-screen images), far below maxMemoryAllocationCount, so sub-allocation would buy little.
// The render graph aliases transient images by binding several images to one allocation, which is
// why an allocation is a separate object from the images bound to it. The allocator picks the
// memory type, maps host-visible memory, keeps byte counts for the benchmark's memory table, and
// turns out-of-memory into an error naming what was being allocated.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "vk/check.h"

namespace nimbus {

class Context;

// The error for a failed vkAllocateMemory: "out of device memory while allocating image 'hdr'
// (3.5 MiB): try a smaller --width/--height".
VulkanError allocation_error(VkResult result, const std::string& what, VkDeviceSize bytes);

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // non-null for host-visible allocations
  explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

enum class MemoryUse {
  DeviceLocal,   // images and buffers only the GPU touches
  HostReadback,  // buffers the GPU writes and the host reads (frame dumps)
  HostUpload,    // buffers the host writes and the GPU reads
};

class Allocator {
 public:
  explicit Allocator(const Context& context);
  ~Allocator();
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;

  // `what` names the resource in error messages ("transient memory slot 2 (hdr, ldr)").
  Allocation allocate(const VkMemoryRequirements& requirements, MemoryUse use,
                      const std::string& what);
  void free(Allocation& allocation);

  VkDeviceSize bytes_in_use() const { return in_use_; }
  VkDeviceSize peak_bytes() const { return peak_; }
  uint32_t live_allocations() const { return live_; }
  // Device memory held by every allocator of the process (the soak checks it stays flat).
  static VkDeviceSize process_bytes_in_use();

 private:
  uint32_t find_type(uint32_t type_bits, MemoryUse use, const std::string& what) const;

  const Context& context_;
  VkPhysicalDeviceMemoryProperties properties_{};
  VkDeviceSize in_use_ = 0;
  VkDeviceSize peak_ = 0;
  uint32_t live_ = 0;
};

}  // namespace nimbus
