// A GLFW window with a Vulkan surface and swapchain. The swapchain is recreated when the window
// changes size or the surface reports it out of date; a minimised window (zero-size framebuffer)
// has no swapchain until it is restored.
#pragma once

// Vulkan first: GLFW declares its Vulkan functions only when it sees the Vulkan header.
#include <vulkan/vulkan.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdint>
#include <string>
#include <vector>

#include "vk/resources.h"

namespace nimbus {

class Context;

enum class PresentMode { Fifo, Mailbox, Immediate };

// GLFW's lifetime and the instance extensions a window needs; throws if there is no display.
class WindowSystem {
 public:
  WindowSystem();
  ~WindowSystem();
  std::vector<const char*> instance_extensions() const;
};

class Window {
 public:
  Window(const Context& context, uint32_t width, uint32_t height, const std::string& title,
         PresentMode mode);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const { return glfwWindowShouldClose(window_); }
  // True when there is nothing to draw into (minimised, or zero-size framebuffer).
  bool minimised() const;

  // Recreates the swapchain if the framebuffer size changed or it was marked stale. Returns
  // false while minimised.
  bool ensure_swapchain();
  // Acquires the next image; false when the swapchain is out of date (call ensure_swapchain).
  bool acquire(uint32_t& index);
  // Presents image `index` after `wait`; marks the swapchain stale when out of date.
  void present(uint32_t index, VkSemaphore wait);

  VkSemaphore image_available() const { return image_available_; }
  VkSemaphore render_finished(uint32_t index) const { return render_finished_[index]; }
  const std::vector<Image>& images() const { return images_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  uint32_t generation() const { return generation_; }  // bumps with every recreation
  static constexpr VkImageUsageFlags k_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                               VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                               VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

 private:
  void create_swapchain();
  void destroy_swapchain();

  const Context& context_;
  GLFWwindow* window_ = nullptr;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  std::vector<Image> images_;
  VkSemaphore image_available_ = VK_NULL_HANDLE;
  std::vector<VkSemaphore> render_finished_;
  bool stale_ = true;
  uint32_t generation_ = 0;
};

}  // namespace nimbus
