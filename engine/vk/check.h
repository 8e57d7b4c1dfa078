// Vulkan error handling: every call that returns VkResult goes through NIMBUS_VK, which throws a
// VulkanError naming the call, the result and what it usually means. The app catches it at the
// top and exits with a clear message instead of crashing (device lost, out of memory, ...).
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace nimbus {

class VulkanError : public std::runtime_error {
 public:
  VulkanError(const std::string& what, VkResult result)
      : std::runtime_error(what), result_(result) {}
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

// "VK_ERROR_DEVICE_LOST" and friends.
std::string vk_result_name(VkResult result);

// Throws VulkanError when result is an error; `call` is the source text of the call.
void vk_check(VkResult result, const char* call);

}  // namespace nimbus

#define NIMBUS_VK(call) ::nimbus::vk_check((call), #call)
