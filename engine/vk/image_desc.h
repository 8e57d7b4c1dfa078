// The shape of an image or buffer before any GPU object exists: what vk/resources.h creates
// them from, and what the render graph plans barriers, lifetimes and memory with.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace nimbus {

struct ImageDesc {
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t depth = 1;  // > 1 makes a 3D image (noise volumes)
  uint32_t mip_levels = 1;
  VkFormat format = VK_FORMAT_UNDEFINED;

  bool is_3d() const { return depth > 1; }
  bool operator==(const ImageDesc&) const = default;
};

struct BufferDesc {
  VkDeviceSize size = 0;
  bool operator==(const BufferDesc&) const = default;
};

// Bytes per texel of the formats Nimbus uses; throws for others.
uint32_t format_bytes(VkFormat format);
std::string format_name(VkFormat format);

// Size of the whole mip chain, without driver padding: what planning uses when no device is
// around to ask (unit tests, and the printed plan before GPU resources exist).
VkDeviceSize estimate_bytes(const ImageDesc& desc);

}  // namespace nimbus
