#include "vk/allocator.h"

#include <atomic>
#include <cstdio>
#include <stdexcept>

#include "vk/check.h"
#include "vk/context.h"
#include "vk/fault_injection.h"

namespace nimbus {

namespace {
std::atomic<VkDeviceSize> g_process_bytes{0};
}  // namespace

VkDeviceSize Allocator::process_bytes_in_use() {
  return g_process_bytes.load();
}

Allocator::Allocator(const Context& context) : context_(context) {
  vkGetPhysicalDeviceMemoryProperties(context.physical_device(), &properties_);
}

Allocator::~Allocator() = default;

namespace {
// "12.3 MiB", "4.0 KiB": sizes in messages.
std::string size_text(VkDeviceSize bytes) {
  char text[32];
  if (bytes < 1024 * 1024)
    std::snprintf(text, sizeof text, "%.1f KiB", double(bytes) / 1024);
  else
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024 * 1024));
  return text;
}
}  // namespace

VulkanError allocation_error(VkResult result, const std::string& what, VkDeviceSize bytes) {
  const std::string size = " (" + size_text(bytes) + ")";
  switch (result) {
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      return VulkanError("out of device memory while allocating " + what + size +
                             ": try a smaller --width/--height",
                         result);
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      return VulkanError("out of host memory while allocating " + what + size, result);
    default:
      return VulkanError("cannot allocate " + what + size + ": " + vk_result_name(result), result);
  }
}

uint32_t Allocator::find_type(uint32_t type_bits, MemoryUse use, const std::string& what) const {
  // Preferred flags first, then the bare minimum that still works.
  VkMemoryPropertyFlags wanted[2];
  switch (use) {
    case MemoryUse::DeviceLocal:
      wanted[0] = wanted[1] = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      break;
    case MemoryUse::HostReadback:
      wanted[0] = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                  VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      wanted[1] = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::HostUpload:
      wanted[0] = wanted[1] =
          VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
  }
  for (VkMemoryPropertyFlags flags : wanted)
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & flags) == flags)
        return i;
  throw std::runtime_error("no suitable memory type for " + what);
}

Allocation Allocator::allocate(const VkMemoryRequirements& requirements, MemoryUse use,
                               const std::string& what) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = find_type(requirements.memoryTypeBits, use, what);
  Allocation out;
  VkResult result = fault::should_fail(fault::Site::Allocation)
                        ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                        : vkAllocateMemory(context_.device(), &info, nullptr, &out.memory);
  if (result != VK_SUCCESS) throw allocation_error(result, what, requirements.size);
  out.size = requirements.size;
  if (use != MemoryUse::DeviceLocal)
    NIMBUS_VK(vkMapMemory(context_.device(), out.memory, 0, VK_WHOLE_SIZE, 0, &out.mapped));
  context_.set_name(out.memory, VK_OBJECT_TYPE_DEVICE_MEMORY, what);
  in_use_ += out.size;
  g_process_bytes += out.size;
  peak_ = std::max(peak_, in_use_);
  ++live_;
  return out;
}

void Allocator::free(Allocation& allocation) {
  if (!allocation) return;
  vkFreeMemory(context_.device(), allocation.memory, nullptr);  // unmaps implicitly
  in_use_ -= allocation.size;
  g_process_bytes -= allocation.size;
  --live_;
  allocation = {};
}

}  // namespace nimbus
