#include "vk/image_desc.h"

#include <algorithm>
#include <stdexcept>

namespace nimbus {

uint32_t format_bytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM:
      return 1;
    case VK_FORMAT_R8G8_UNORM:
      return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
      return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
      return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return 16;
    default:
      throw std::invalid_argument("unsupported image format " + std::to_string(format));
  }
}

std::string format_name(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM:
      return "r8";
    case VK_FORMAT_R8G8_UNORM:
      return "rg8";
    case VK_FORMAT_R8G8B8A8_UNORM:
      return "rgba8";
    case VK_FORMAT_R8G8B8A8_SRGB:
      return "rgba8_srgb";
    case VK_FORMAT_B8G8R8A8_UNORM:
      return "bgra8";
    case VK_FORMAT_B8G8R8A8_SRGB:
      return "bgra8_srgb";
    case VK_FORMAT_R32_SFLOAT:
      return "r32f";
    case VK_FORMAT_R32_UINT:
      return "r32ui";
    case VK_FORMAT_R16G16_SFLOAT:
      return "rg16f";
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
      return "r11g11b10f";
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      return "rgba16f";
    case VK_FORMAT_R32G32_SFLOAT:
      return "rg32f";
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return "rgba32f";
    default:
      return "format " + std::to_string(format);
  }
}

VkDeviceSize estimate_bytes(const ImageDesc& desc) {
  VkDeviceSize total = 0;
  uint32_t w = desc.width, h = desc.height, d = desc.depth;
  for (uint32_t level = 0; level < std::max(desc.mip_levels, 1u); ++level) {
    total += VkDeviceSize(w) * h * d * format_bytes(desc.format);
    w = std::max(w / 2, 1u);
    h = std::max(h / 2, 1u);
    d = std::max(d / 2, 1u);
  }
  return total;
}

}  // namespace nimbus
