// The Vulkan context: one instance, one physical device, one logical device with a single queue
// that does compute, transfer (and graphics/present when a window asks for it).
//
// Requirements: Vulkan 1.3 with synchronization2 and maintenance4.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace nimbus {

struct ContextOptions {
  // Turns on VK_LAYER_KHRONOS_validation with synchronization validation. Also enabled by the
  // environment variable NIMBUS_VALIDATION=1 (true, yes, on; 0, false, no, off leave it to this
  // flag; any other value throws EnvSwitchError, see vk/env_switch.h).
  bool validation = false;
  // Case-insensitive substring of the device name to use ("llvmpipe", "NVIDIA"). Empty: prefer a
  // discrete GPU, then integrated, virtual, CPU. Also read from NIMBUS_DEVICE when empty.
  std::string device_name;
  // Extra instance extensions (a window system's surface extensions).
  std::vector<const char*> instance_extensions;
  // Enable VK_KHR_swapchain on the device.
  bool swapchain = false;
};

class Context {
 public:
  explicit Context(ContextOptions options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string device_name() const { return properties_.deviceName; }
  std::string driver_info() const { return driver_info_; }
  bool validation_enabled() const { return validation_; }

  // Warnings and errors reported by the validation layer so far.
  uint32_t validation_message_count() const { return messages_.load(); }

  // Debug-utils helpers; no-ops when the extension is unavailable.
  void set_name(VkObjectType type, uint64_t handle, const std::string& name) const;
  template <typename Handle>
  void set_name(Handle handle, VkObjectType type, const std::string& name) const {
    set_name(type, reinterpret_cast<uint64_t>(handle), name);
  }
  void begin_label(VkCommandBuffer cmd, const std::string& label) const;
  void end_label(VkCommandBuffer cmd) const;

  // Lists every physical device as "name (type)" lines, for error messages and --list-devices.
  std::vector<std::string> describe_devices() const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user);
  void create_instance(const ContextOptions& options);
  void pick_physical_device(const std::string& wanted);
  void create_device(bool swapchain);
  void destroy();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties properties_{};
  std::string driver_info_;
  bool validation_ = false;
  bool debug_utils_ = false;
  std::atomic<uint32_t> messages_{0};
  // The label being recorded: record-time hazards often carry no command-buffer label, and the
  // layer calls back synchronously while the pass records, so this names the pass.
  mutable std::string recording_label_;

  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  PFN_vkCmdBeginDebugUtilsLabelEXT cmd_begin_label_ = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT cmd_end_label_ = nullptr;
};

}  // namespace nimbus
