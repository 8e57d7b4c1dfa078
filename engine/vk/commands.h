// One command buffer with its pool and fence: record, submit, wait. Nimbus keeps one frame in
// flight, which keeps history and readback simple and costs nothing on lavapipe.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace nimbus {

class Context;

class CommandRunner {
 public:
  explicit CommandRunner(const Context& context);
  ~CommandRunner();
  CommandRunner(const CommandRunner&) = delete;
  CommandRunner& operator=(const CommandRunner&) = delete;

  // `what` names the work in errors: "the GPU was lost (VK_ERROR_DEVICE_LOST) during frame 3".
  VkCommandBuffer begin(std::string what = "the GPU's work");
  // Ends, submits and waits, with no time limit unless NIMBUS_GPU_TIMEOUT_S sets one
  // (vk/gpu_wait.h; a wait past it throws VulkanError naming the work), and a note on stderr
  // while a long one runs. A lost device (or NIMBUS_FAULT=device-lost:N) throws VulkanError
  // naming the work; the command buffer may then still be pending, so the owner waits for the
  // device before destroying what it used (FrameRunner::reset does).
  void submit_and_wait();
  // The same, waiting on `wait` (at ALL_COMMANDS) first and signalling `signal` after: the
  // swapchain's acquire and present semaphores.
  void submit_and_wait(VkSemaphore wait, VkSemaphore signal);

 private:
  const Context& context_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::string what_;
  bool pending_ = false;  // submitted, and the wait for it failed

  VkResult wait_for_fence() const;
};

}  // namespace nimbus
