// Descriptor sets for one frame's dispatches. Sets live exactly one frame: they come from pools
// that are reset wholesale when that frame slot comes round again, so nothing is cached or freed
// one by one. (Push descriptors would be simpler, but the validation layer Debian ships does not
// track them in synchronization validation, and the graph's barriers must be checked.)
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace nimbus {

class Context;

class DescriptorArena {
 public:
  // `frames_in_flight`: frame f reuses the pools of frame f - frames_in_flight, which must have
  // finished on the GPU.
  explicit DescriptorArena(const Context& context, uint32_t frames_in_flight = 2);
  ~DescriptorArena();
  DescriptorArena(const DescriptorArena&) = delete;
  DescriptorArena& operator=(const DescriptorArena&) = delete;

  void begin_frame(uint64_t frame);
  VkDescriptorSet allocate(VkDescriptorSetLayout layout);

 private:
  VkDescriptorPool create_pool();
  const Context& context_;
  std::vector<std::vector<VkDescriptorPool>> pools_;  // per frame slot; last one is active
  size_t slot_ = 0;
};

}  // namespace nimbus
