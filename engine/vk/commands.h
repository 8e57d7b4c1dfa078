// One command buffer with its pool and fence: record, submit, wait. Nimbus keeps one frame in
// flight, which keeps history and readback simple and costs nothing on lavapipe.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace nimbus {

class Context;

class CommandRunner {
 public:
  explicit CommandRunner(const Context& context);
  ~CommandRunner();
  CommandRunner(const CommandRunner&) = delete;
  CommandRunner& operator=(const CommandRunner&) = delete;

  VkCommandBuffer begin();
  // Ends, submits and waits; `timeout_ns` turns a hung GPU into an error, not a hang.
  void submit_and_wait(uint64_t timeout_ns = 60ull * 1000 * 1000 * 1000);
  // The same, waiting on `wait` (at ALL_COMMANDS) first and signalling `signal` after: the
  // swapchain's acquire and present semaphores.
  void submit_and_wait(VkSemaphore wait, VkSemaphore signal,
                       uint64_t timeout_ns = 60ull * 1000 * 1000 * 1000);

 private:
  const Context& context_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace nimbus
