#include "vk/allocator.h"

#include <stdexcept>

#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {

Allocator::Allocator(const Context& context) : context_(context) {
  vkGetPhysicalDeviceMemoryProperties(context.physical_device(), &properties_);
}

Allocator::~Allocator() = default;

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
  VkResult result = vkAllocateMemory(context_.device(), &info, nullptr, &out.memory);
  if (result != VK_SUCCESS)
    throw VulkanError("cannot allocate " + std::to_string(requirements.size >> 10) + " KiB for " +
                          what + ": " + vk_result_name(result),
                      result);
  out.size = requirements.size;
  if (use != MemoryUse::DeviceLocal)
    NIMBUS_VK(vkMapMemory(context_.device(), out.memory, 0, VK_WHOLE_SIZE, 0, &out.mapped));
  context_.set_name(out.memory, VK_OBJECT_TYPE_DEVICE_MEMORY, what);
  in_use_ += out.size;
  peak_ = std::max(peak_, in_use_);
  ++live_;
  return out;
}

void Allocator::free(Allocation& allocation) {
  if (!allocation) return;
  vkFreeMemory(context_.device(), allocation.memory, nullptr);  // unmaps implicitly
  in_use_ -= allocation.size;
  --live_;
  allocation = {};
}

}  // namespace nimbus
