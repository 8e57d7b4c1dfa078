#include "window/window.h"

#include <algorithm>
#include <stdexcept>

#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {

WindowSystem::WindowSystem() {
  glfwSetErrorCallback(
      [](int, const char* message) { std::fprintf(stderr, "glfw: %s\n", message); });
  if (!glfwInit())
    throw std::runtime_error(
        "cannot open a window: no display (set DISPLAY, or run under xvfb-run)");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw std::runtime_error("GLFW finds no Vulkan loader for windows");
  }
}

WindowSystem::~WindowSystem() {
  glfwTerminate();
}

std::vector<const char*> WindowSystem::instance_extensions() const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  return std::vector<const char*>(names, names + count);
}

Window::Window(const Context& context, uint32_t width, uint32_t height, const std::string& title,
               PresentMode mode)
    : context_(context) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_)
    throw std::runtime_error("cannot create a " + std::to_string(width) + "x" +
                             std::to_string(height) + " window");
  NIMBUS_VK(glfwCreateWindowSurface(context.instance(), window_, nullptr, &surface_));
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(context.physical_device(), context.queue_family(), surface_,
                                       &supported);
  if (!supported)
    throw std::runtime_error(context.device_name() + " cannot present to this window");
  VkPresentModeKHR wanted = mode == PresentMode::Mailbox     ? VK_PRESENT_MODE_MAILBOX_KHR
                            : mode == PresentMode::Immediate ? VK_PRESENT_MODE_IMMEDIATE_KHR
                                                             : VK_PRESENT_MODE_FIFO_KHR;
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), surface_, &count, nullptr);
  std::vector<VkPresentModeKHR> modes(count);
  vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), surface_, &count,
                                            modes.data());
  present_mode_ = std::find(modes.begin(), modes.end(), wanted) != modes.end()
                      ? wanted
                      : VK_PRESENT_MODE_FIFO_KHR;
  if (present_mode_ != wanted)
    std::fprintf(stderr, "nimbus: present mode unavailable, using FIFO\n");
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  NIMBUS_VK(vkCreateSemaphore(context.device(), &info, nullptr, &image_available_));
}

Window::~Window() {
  vkDeviceWaitIdle(context_.device());
  destroy_swapchain();
  vkDestroySemaphore(context_.device(), image_available_, nullptr);
  if (surface_) vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
  if (window_) glfwDestroyWindow(window_);
}

bool Window::minimised() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w == 0 || h == 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED);
}

bool Window::ensure_swapchain() {
  if (minimised()) return false;
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (stale_ || !swapchain_ || uint32_t(w) != extent_.width || uint32_t(h) != extent_.height) {
    vkDeviceWaitIdle(context_.device());
    create_swapchain();
  }
  return true;
}

void Window::create_swapchain() {
  VkPhysicalDevice physical = context_.physical_device();
  VkSurfaceCapabilitiesKHR caps;
  NIMBUS_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface_, &caps));
  if ((caps.supportedUsageFlags & k_usage) != k_usage)
    throw std::runtime_error("the window's swapchain cannot be blitted to and read back");
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface_, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface_, &count, formats.data());
  // The frame is sRGB-encoded already: a UNORM swapchain takes it as it is.
  auto it = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
    return f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM;
  });
  if (it == formats.end()) throw std::runtime_error("the window offers no 8-bit UNORM format");
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  VkExtent2D extent =
      caps.currentExtent.width != UINT32_MAX
          ? caps.currentExtent
          : VkExtent2D{
                std::clamp(uint32_t(w), caps.minImageExtent.width, caps.maxImageExtent.width),
                std::clamp(uint32_t(h), caps.minImageExtent.height, caps.maxImageExtent.height)};
  VkSwapchainKHR old = swapchain_;
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = std::max(caps.minImageCount, 2u);
  if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
  info.imageFormat = it->format;
  info.imageColorSpace = it->colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = k_usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = present_mode_;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  VkSwapchainKHR created;
  NIMBUS_VK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created));
  destroy_swapchain();
  swapchain_ = created;
  format_ = it->format;
  extent_ = extent;
  uint32_t n = 0;
  vkGetSwapchainImagesKHR(context_.device(), swapchain_, &n, nullptr);
  std::vector<VkImage> raw(n);
  vkGetSwapchainImagesKHR(context_.device(), swapchain_, &n, raw.data());
  ImageDesc desc{.width = extent.width, .height = extent.height, .format = format_};
  VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (uint32_t i = 0; i < n; ++i) {
    images_.push_back(
        Image::wrap(context_, raw[i], desc, k_usage, "swapchain " + std::to_string(i)));
    VkSemaphore s;
    NIMBUS_VK(vkCreateSemaphore(context_.device(), &sem, nullptr, &s));
    render_finished_.push_back(s);
  }
  stale_ = false;
  ++generation_;
}

void Window::destroy_swapchain() {
  images_.clear();
  for (VkSemaphore s : render_finished_) vkDestroySemaphore(context_.device(), s, nullptr);
  render_finished_.clear();
  if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

bool Window::acquire(uint32_t& index) {
  VkResult r = vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX, image_available_,
                                     VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    stale_ = true;
    return false;
  }
  if (r == VK_SUBOPTIMAL_KHR)
    stale_ = true;  // use it, recreate next frame
  else
    NIMBUS_VK(r);
  return true;
}

void Window::present(uint32_t index, VkSemaphore wait) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &index;
  VkResult r = vkQueuePresentKHR(context_.queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
    stale_ = true;
  else
    NIMBUS_VK(r);
}

}  // namespace nimbus
