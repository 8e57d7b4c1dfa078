#include "vk/commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "vk/check.h"
#include "vk/context.h"
#include "vk/fault_injection.h"
#include "vk/gpu_wait.h"

namespace nimbus {

CommandRunner::CommandRunner(const Context& context) : context_(context) {
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = context.queue_family();
  NIMBUS_VK(vkCreateCommandPool(context.device(), &pool_info, nullptr, &pool_));
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  NIMBUS_VK(vkAllocateCommandBuffers(context.device(), &alloc, &cmd_));
  context.set_name(cmd_, VK_OBJECT_TYPE_COMMAND_BUFFER, "frame commands");
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  NIMBUS_VK(vkCreateFence(context.device(), &fence_info, nullptr, &fence_));
}

CommandRunner::~CommandRunner() {
  // A failed wait can leave the submission pending; the pool cannot go while it runs. (On a
  // really lost device this returns at once.)
  if (pending_) vkQueueWaitIdle(context_.queue());
  vkDestroyFence(context_.device(), fence_, nullptr);
  vkDestroyCommandPool(context_.device(), pool_, nullptr);
}

VkCommandBuffer CommandRunner::begin(std::string what) {
  what_ = std::move(what);
  NIMBUS_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  NIMBUS_VK(vkBeginCommandBuffer(cmd_, &info));
  return cmd_;
}

void CommandRunner::submit_and_wait() {
  submit_and_wait(VK_NULL_HANDLE, VK_NULL_HANDLE);
}

VkResult CommandRunner::wait_for_fence() const {
  using clock = std::chrono::steady_clock;
  const GpuWaitPolicy& policy = gpu_wait_policy();
  const clock::time_point start = clock::now();
  auto waited = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  double next_note = policy.first_note_s;
  for (;;) {
    // Waits of at most a second, so that the notes and the limit keep to the second; a zero
    // timeout only polls the fence.
    double slice_s = 1.0;
    if (policy.limit_s > 0) slice_s = std::clamp(policy.limit_s - waited(), 0.0, 1.0);
    VkResult result = vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE,
                                      static_cast<uint64_t>(slice_s * 1e9));
    if (result != VK_TIMEOUT) return result;
    const double now = waited();
    if (policy.limit_s > 0 && now >= policy.limit_s) return VK_TIMEOUT;
    if (now >= next_note) {
      std::fprintf(stderr, "%s\n", gpu_wait_note(what_, now).c_str());
      next_note += policy.note_every_s;
    }
  }
}

void CommandRunner::submit_and_wait(VkSemaphore wait, VkSemaphore signal) {
  NIMBUS_VK(vkEndCommandBuffer(cmd_));
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd_;
  VkSemaphoreSubmitInfo wait_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait_info.semaphore = wait;
  wait_info.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSemaphoreSubmitInfo signal_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal_info.semaphore = signal;
  signal_info.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  submit.waitSemaphoreInfoCount = wait ? 1 : 0;
  submit.pWaitSemaphoreInfos = &wait_info;
  submit.signalSemaphoreInfoCount = signal ? 1 : 0;
  submit.pSignalSemaphoreInfos = &signal_info;
  VkResult result = vkQueueSubmit2(context_.queue(), 1, &submit, fence_);
  if (result == VK_SUCCESS) {
    pending_ = true;
    result = wait_for_fence();
    // Injected after a real submission: the work is pending, as when a GPU is lost mid-frame.
    if (fault::should_fail(fault::Site::Submit)) result = VK_ERROR_DEVICE_LOST;
  }
  if (result == VK_TIMEOUT) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", gpu_wait_policy().limit_s);
    throw VulkanError(
        "the GPU did not finish " + what_ + " within NIMBUS_GPU_TIMEOUT_S=" + limit + " s", result);
  }
  if (result == VK_ERROR_DEVICE_LOST)
    throw VulkanError("the GPU was lost (VK_ERROR_DEVICE_LOST) during " + what_ +
                          ": a driver crash, a GPU hang or a timeout",
                      result);
  NIMBUS_VK(result);
  pending_ = false;
  NIMBUS_VK(vkResetFences(context_.device(), 1, &fence_));
}

}  // namespace nimbus
