#include "vk/check.h"

// vulkan.hpp only here, for vk::to_string: it is heavy to compile.
#include <vulkan/vulkan.hpp>

namespace nimbus {

std::string vk_result_name(VkResult result) {
  return "VK_" + vk::to_string(static_cast<vk::Result>(result));
}

namespace {
const char* hint(VkResult result) {
  switch (result) {
    case VK_ERROR_DEVICE_LOST:
      return " (the GPU device was lost: a driver crash, a GPU hang or a timeout)";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      return " (out of GPU memory: try a smaller --width/--height)";
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      return " (out of host memory)";
    case VK_ERROR_INITIALIZATION_FAILED:
    case VK_ERROR_INCOMPATIBLE_DRIVER:
      return " (no usable Vulkan driver: install mesa-vulkan-drivers for lavapipe)";
    case VK_ERROR_LAYER_NOT_PRESENT:
      return " (install vulkan-validationlayers to run with validation)";
    default:
      return "";
  }
}
}  // namespace

void vk_check(VkResult result, const char* call) {
  if (result >= 0) return;
  // Trim the argument list: "vkQueueSubmit2(queue, ...)" -> "vkQueueSubmit2".
  std::string name(call);
  if (auto paren = name.find('('); paren != std::string::npos) name.resize(paren);
  throw VulkanError(name + " failed: " + vk_result_name(result) + hint(result), result);
}

}  // namespace nimbus
