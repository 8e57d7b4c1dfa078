#include "ui/ui_layer.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <stdexcept>

#include "graph/gpu_graph.h"
#include "vk/check.h"
#include "vk/commands.h"
#include "vk/context.h"
#include "window/input_device.h"
#include "window/window.h"

namespace nimbus {

UiLayer::UiLayer(const Context& context, Window& window) : context_(context), window_(window) {
  try {
    init();
  } catch (...) {
    destroy();
    throw;
  }
}

void UiLayer::init() {
  const Context& context = context_;
  Window& window = window_;
  window.ensure_swapchain();
  const VkImageLayout layout = access_info(Access::ColorAttachment).layout;
  VkAttachmentDescription color{};
  color.format = window.format();
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = layout;
  color.finalLayout = layout;
  VkAttachmentReference ref{0, layout};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  NIMBUS_VK(vkCreateRenderPass(context.device(), &info, nullptr, &render_pass_));

  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = 16;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  NIMBUS_VK(vkCreateDescriptorPool(context.device(), &pool, nullptr, &pool_));

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to wherever the demo runs
  ImGui::StyleColorsDark();
  // A HiDPI screen reports a content scale above 1: sizes and text grow with it (1 to 4).
  float xscale = 1, yscale = 1;
  glfwGetWindowContentScale(window.handle(), &xscale, &yscale);
  scale_ = std::clamp(std::max(xscale, yscale), 1.0f, 4.0f);
  ImGui::GetStyle().ScaleAllSizes(scale_);
  ImGui::GetIO().FontGlobalScale = scale_;
  ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
  glfw_backend_ = true;
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = context.instance();
  init.PhysicalDevice = context.physical_device();
  init.Device = context.device();
  init.QueueFamily = context.queue_family();
  init.Queue = context.queue();
  init.DescriptorPool = pool_;
  init.MinImageCount = 2;
  init.ImageCount = static_cast<uint32_t>(std::max<size_t>(window.images().size(), 2));
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = [](VkResult r) { vk_check(r, "ImGui Vulkan backend"); };
  if (!ImGui_ImplVulkan_Init(&init, render_pass_))
    throw std::runtime_error("cannot start Dear ImGui");
  vulkan_backend_ = true;
  // The font atlas goes up once, on a command buffer of its own.
  CommandRunner upload(context);
  ImGui_ImplVulkan_CreateFontsTexture(upload.begin("the UI's font upload"));
  upload.submit_and_wait();
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  sync_framebuffers();
}

UiLayer::~UiLayer() {
  destroy();
}

void UiLayer::destroy() {
  vkDeviceWaitIdle(context_.device());
  if (vulkan_backend_) ImGui_ImplVulkan_Shutdown();
  if (glfw_backend_) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  vulkan_backend_ = glfw_backend_ = false;
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(context_.device(), fb, nullptr);
  vkDestroyDescriptorPool(context_.device(), pool_, nullptr);
  vkDestroyRenderPass(context_.device(), render_pass_, nullptr);
}

void UiLayer::sync_framebuffers() {
  if (generation_ == window_.generation() && !framebuffers_.empty()) return;
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(context_.device(), fb, nullptr);
  framebuffers_.clear();
  for (const Image& image : window_.images()) {
    VkImageView view = image.view();
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = render_pass_;
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = window_.extent().width;
    info.height = window_.extent().height;
    info.layers = 1;
    VkFramebuffer fb;
    NIMBUS_VK(vkCreateFramebuffer(context_.device(), &info, nullptr, &fb));
    framebuffers_.push_back(fb);
  }
  generation_ = window_.generation();
}

void UiLayer::new_frame(const InputDevice* scripted) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (scripted) {  // what the backend polled from GLFW gives way to the script's device
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(float(scripted->x()), float(scripted->y()));
    for (int b = 0; b < 5; ++b) io.MouseDown[b] = scripted->button_held(b);
    for (int k = 0; k < InputDevice::k_keys && k < int(IM_ARRAYSIZE(io.KeysDown)); ++k)
      io.KeysDown[k] = scripted->held(k);
    io.MouseWheel += float(scripted->scrolled());
  }
  ImGui::NewFrame();
}

void UiLayer::end_frame() {
  ImGui::Render();
}

void UiLayer::add_pass(RenderGraph& graph, ImageHandle target) {
  graph.add_pass("ui").color_attachment(target).execute([this](PassContext& ctx) {
    ImDrawData* data = ImGui::GetDrawData();
    if (!data || data->CmdListsCount == 0) return;
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass_;
    begin.framebuffer = framebuffers_.at(image_index_);
    begin.renderArea.extent = window_.extent();
    vkCmdBeginRenderPass(ctx.cmd(), &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(data, ctx.cmd());
    vkCmdEndRenderPass(ctx.cmd());
  });
}

}  // namespace nimbus
