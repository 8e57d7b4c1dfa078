// Dear ImGui over the presented image. libimgui's Vulkan backend draws inside a render pass; this
// one loads and stores the swapchain image and keeps it in COLOR_ATTACHMENT_OPTIMAL from start
// to end (no layout transitions, no subpass dependencies), so the render graph plans every
// barrier around it like any other pass's.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "graph/render_graph.h"

struct GLFWwindow;

namespace nimbus {

class Context;
class InputDevice;
class Window;

class UiLayer {
 public:
  UiLayer(const Context& context, Window& window);
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  // Before any ImGui:: call of the frame. With `scripted` (an input script runs), the mouse and
  // keys Dear ImGui sees are that device's, not GLFW's.
  void new_frame(const InputDevice* scripted = nullptr);
  void end_frame();  // ImGui::Render
  // Framebuffers follow the window's swapchain; call after it may have been recreated.
  void sync_framebuffers();
  void set_image_index(uint32_t index) { image_index_ = index; }
  // The window's content scale the UI was sized for (1 on an ordinary screen, up to 4).
  float scale() const { return scale_; }

  // The graph pass that draws the UI into `target` (the swapchain image).
  void add_pass(RenderGraph& graph, ImageHandle target);

 private:
  void init();
  void destroy();  // undoes what init() got to, so a failed start leaks nothing

  const Context& context_;
  Window& window_;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers_;
  uint32_t generation_ = 0;
  uint32_t image_index_ = 0;
  float scale_ = 1;
  bool glfw_backend_ = false, vulkan_backend_ = false;
};

}  // namespace nimbus
