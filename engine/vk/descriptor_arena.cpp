#include "vk/descriptor_arena.h"

#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {

DescriptorArena::DescriptorArena(const Context& context, uint32_t frames_in_flight)
    : context_(context), pools_(frames_in_flight) {}

DescriptorArena::~DescriptorArena() {
  for (auto& slot : pools_)
    for (VkDescriptorPool pool : slot) vkDestroyDescriptorPool(context_.device(), pool, nullptr);
}

VkDescriptorPool DescriptorArena::create_pool() {
  // Sized for a frame of a few dozen dispatches; another pool is added when one runs out.
  const VkDescriptorPoolSize sizes[] = {
      {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 256},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 256},
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 128},
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 128},
  };
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = 128;
  info.poolSizeCount = 4;
  info.pPoolSizes = sizes;
  VkDescriptorPool pool;
  NIMBUS_VK(vkCreateDescriptorPool(context_.device(), &info, nullptr, &pool));
  return pool;
}

void DescriptorArena::begin_frame(uint64_t frame) {
  slot_ = frame % pools_.size();
  for (VkDescriptorPool pool : pools_[slot_])
    NIMBUS_VK(vkResetDescriptorPool(context_.device(), pool, 0));
}

VkDescriptorSet DescriptorArena::allocate(VkDescriptorSetLayout layout) {
  auto& pools = pools_[slot_];
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (pools.empty() || attempt == 1) pools.push_back(create_pool());
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pools.back();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    VkResult result = vkAllocateDescriptorSets(context_.device(), &info, &set);
    if (result == VK_SUCCESS) return set;
    if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL)
      NIMBUS_VK(result);
  }
  throw VulkanError("cannot allocate a descriptor set", VK_ERROR_OUT_OF_POOL_MEMORY);
}

}  // namespace nimbus
