// nimbus demo: fly through the clouds and tune them live. A GLFW window presents the render
// graph's frame (through a blit pass) with Dear ImGui over it; every scene key has a widget,
// generated from the scene key table; timings come from the same PassTimer as `profile`.
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>

#include "app/commands.h"
#include "io/image_writer.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"
#include "timing/capture_files.h"
#include "ui/scene_panel.h"
#include "ui/ui_layer.h"
#include "vk/context.h"
#include "window/window.h"

namespace nimbus {
namespace {

// Everything the graph is built from: any change rebuilds it. Camera and time are read every
// frame instead, so flying keeps the temporal history.
std::string structure_key(Scene s, uint32_t view) {
  s.camera = {};
  s.time_s = 0;
  return scene_to_json(s) + std::to_string(view);
}

struct Screenshot {
  std::string path;
  bool pending = false;
};

void save_screenshot(const std::string& path, const Buffer& ldr, const Buffer& hdr, uint32_t w,
                     uint32_t h, VkFormat swapchain_format) {
  auto format = image_format_for(path);
  if (format == ImageFileFormat::Exr) {
    std::vector<uint16_t> halves(size_t(w) * h * 4);
    std::memcpy(halves.data(), hdr.mapped(), halves.size() * 2);
    write_exr(path, w, h, halves);
  } else {
    std::vector<uint8_t> rgba(size_t(w) * h * 4);
    std::memcpy(rgba.data(), ldr.mapped(), rgba.size());
    if (swapchain_format == VK_FORMAT_B8G8R8A8_UNORM)
      for (size_t p = 0; p < rgba.size(); p += 4) std::swap(rgba[p], rgba[p + 2]);
    write_png(path, w, h, rgba);
  }
  std::fprintf(stderr, "saved %s\n", path.c_str());
}

}  // namespace

int run_demo(const DemoOptions& options) {
  Scene scene;
  uint32_t resize_frame = 0, resize_w = 0, resize_h = 0;
  try {
    scene = resolve_scene(options.scene, options.sets);
    if (!options.screenshot.empty()) check_output_path(options.screenshot);
    if (!options.resize_at.empty() && std::sscanf(options.resize_at.c_str(), "%u:%ux%u",
                                                  &resize_frame, &resize_w, &resize_h) != 3)
      throw InputError("--resize-at wants FRAME:WIDTHxHEIGHT, not '" + options.resize_at + "'");
  } catch (const SceneError& e) {
    throw InputError(e.what());
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
  PresentMode mode = options.present == "mailbox"     ? PresentMode::Mailbox
                     : options.present == "immediate" ? PresentMode::Immediate
                                                      : PresentMode::Fifo;

  WindowSystem windows;
  Context context({.validation = options.gpu.validation,
                   .device_name = options.gpu.device,
                   .instance_extensions = windows.instance_extensions(),
                   .swapchain = true});
  Window window(context, options.width, options.height, "Nimbus", mode);
  Renderer renderer(context);
  std::unique_ptr<UiLayer> ui;
  if (!options.no_ui) ui = std::make_unique<UiLayer>(context, window);
  CommandRunner commands(context);
  Allocator allocator(context);

  auto live = std::make_shared<Scene>(scene);
  const Scene defaults = scene;
  int view = 0;
  bool paused = false, orbit = false;
  float time_of_day = 14.0f;
  char scene_path[512] = "scene.json";
  Screenshot shot{options.screenshot.empty() ? "nimbus-demo.png" : options.screenshot, false};
  std::deque<double> frame_history;
  std::vector<FrameTiming> last_timings;

  std::unique_ptr<Renderer::LiveGraph> graph;
  std::unique_ptr<PassTimer> timer;
  std::unique_ptr<Buffer> ldr_readback, hdr_readback;
  ImageHandle swap_handle;
  std::string built_key;
  uint32_t built_generation = 0;
  uint64_t graph_frame = 0, frame = 0;
  int restore_in = -1;
  bool capture = false;  // this frame is saved as a screenshot
  double last_time = glfwGetTime();
  double last_x = 0, last_y = 0;

  while (!window.should_close() && (options.frames == 0 || frame < options.frames)) {
    glfwPollEvents();
    // Test hooks: a resize and a minimise/restore in the middle of a run.
    if (resize_w && frame == resize_frame)
      glfwSetWindowSize(window.handle(), int(resize_w), int(resize_h));
    if (options.minimize_at >= 0 && frame == uint64_t(options.minimize_at) && restore_in < 0) {
      glfwIconifyWindow(window.handle());
      restore_in = 3;
    }
    if (restore_in > 0) {
      // Minimised: nothing to draw into; count the frame so the run still ends.
      --restore_in;
      glfwWaitEventsTimeout(0.01);
      if (restore_in == 0) glfwRestoreWindow(window.handle());
      ++frame;
      continue;
    }
    if (!window.ensure_swapchain()) {
      glfwWaitEventsTimeout(0.05);
      continue;
    }

    // Input: mouse-look (right button), WASD/QE fly (Shift faster, Ctrl slower), O orbit,
    // Alt + left drag moves the sun, P pauses time and wind, F12 screenshot.
    const double now = glfwGetTime();
    const float dt = float(std::min(now - last_time, 0.1));
    last_time = now;
    double mx, my;
    glfwGetCursorPos(window.handle(), &mx, &my);
    const bool ui_mouse = ui && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse;
    const bool ui_keys = ui && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard;
    GLFWwindow* w = window.handle();
    if (!ui_mouse && glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
      live->camera.yaw_deg += float(mx - last_x) * 0.15f;
      live->camera.pitch_deg =
          std::clamp(live->camera.pitch_deg - float(my - last_y) * 0.15f, -89.0f, 89.0f);
    }
    if (!ui_mouse && glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
        glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS) {
      live->sun.azimuth_deg += float(mx - last_x) * 0.2f;
      live->sun.elevation_deg =
          std::clamp(live->sun.elevation_deg - float(my - last_y) * 0.2f, -10.0f, 90.0f);
    }
    last_x = mx;
    last_y = my;
    if (!ui_keys) {
      float speed = 200.0f;  // m/s
      if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS) speed *= 10;
      if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS) speed *= 0.1f;
      glm::vec3 forward = compass_direction(live->camera.yaw_deg, 0);
      glm::vec3 right = compass_direction(live->camera.yaw_deg + 90, 0);
      glm::vec3 move(0);
      if (glfwGetKey(w, GLFW_KEY_W) == GLFW_PRESS) move += forward;
      if (glfwGetKey(w, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
      if (glfwGetKey(w, GLFW_KEY_D) == GLFW_PRESS) move += right;
      if (glfwGetKey(w, GLFW_KEY_A) == GLFW_PRESS) move -= right;
      live->camera.east_km += move.x * speed * dt / 1000.0f;
      live->camera.north_km -= move.z * speed * dt / 1000.0f;
      if (glfwGetKey(w, GLFW_KEY_E) == GLFW_PRESS) live->camera.altitude_m += speed * dt;
      if (glfwGetKey(w, GLFW_KEY_Q) == GLFW_PRESS)
        live->camera.altitude_m = std::max(0.0f, live->camera.altitude_m - speed * dt);
      static bool o_was = false, p_was = false, f12_was = false;
      bool o = glfwGetKey(w, GLFW_KEY_O) == GLFW_PRESS, p = glfwGetKey(w, GLFW_KEY_P) == GLFW_PRESS,
           f12 = glfwGetKey(w, GLFW_KEY_F12) == GLFW_PRESS;
      if (o && !o_was) orbit = !orbit;
      if (p && !p_was) paused = !paused;
      if (f12 && !f12_was) shot.pending = true;
      o_was = o, p_was = p, f12_was = f12;
      if (glfwGetKey(w, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(w, 1);
    }
    if (orbit) live->camera.yaw_deg += 10.0f * dt;
    if (!paused && !options.frames) live->time_s += dt;

    if (ui) {
      ui->new_frame();
      ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
      ImGui::SetNextWindowSize(ImVec2(440, float(window.extent().height) - 20),
                               ImGuiCond_FirstUseEver);
      ImGui::Begin("Nimbus");
      ImGui::Text("%s", context.device_name().c_str());
      if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::InputText("file", scene_path, sizeof scene_path);
        if (ImGui::Button("Load")) {
          try {
            *live = load_scene(scene_path);
          } catch (const std::exception& e) {
            std::fprintf(stderr, "nimbus: %s\n", e.what());
          }
        }
        ImGui::SameLine();
        if (ImGui::Button("Save")) {
          std::string text = scene_to_json(*live);
          write_file_atomically(scene_path,
                                {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
        }
        ImGui::SameLine();
        if (ImGui::Button("Reset")) *live = defaults;
        ImGui::SameLine();
        if (ImGui::Button("Screenshot")) shot.pending = true;
        ImGui::Checkbox("pause time and wind (P)", &paused);
        ImGui::Checkbox("orbit (O)", &orbit);
        if (ImGui::SliderFloat("time of day", &time_of_day, 5.0f, 21.0f, "%.1f h")) {
          // A simple sun path: rises in the east at 6, highest in the south at 13, sets at 20.
          float f = (time_of_day - 6.0f) / 14.0f;
          live->sun.elevation_deg = std::max(-5.0f, 60.0f * std::sin(f * 3.14159f));
          live->sun.azimuth_deg = 90.0f + 180.0f * f;
        }
      }
      draw_scene_panels(*live);
      if (ImGui::CollapsingHeader("Debug")) draw_debug_view_combo(view);
      if (ImGui::CollapsingHeader("Timing", ImGuiTreeNodeFlags_DefaultOpen)) {
        std::vector<float> plot(frame_history.begin(), frame_history.end());
        ImGui::PlotLines("GPU ms", plot.data(), int(plot.size()), 0, nullptr, 0.0f, FLT_MAX,
                         ImVec2(0, 50));
        if (!last_timings.empty())
          for (const PassTiming& p : last_timings.back().passes)
            ImGui::Text("%-24s %8.2f ms", p.name.c_str(), p.gpu_ms);
      }
      ImGui::End();
      ui->end_frame();
    }

    // (Re)build the graph when the structure or the size changed.
    const VkExtent2D extent = window.extent();
    std::string key = structure_key(*live, uint32_t(view)) + std::to_string(extent.width) + "x" +
                      std::to_string(extent.height);
    if (!graph || key != built_key || built_generation != window.generation()) {
      vkDeviceWaitIdle(context.device());
      graph.reset();
      timer.reset();
      const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
      ldr_readback =
          std::make_unique<Buffer>(context, allocator, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                   MemoryUse::HostReadback, "screenshot");
      hdr_readback =
          std::make_unique<Buffer>(context, allocator, pixels * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                   MemoryUse::HostReadback, "screenshot hdr");
      BufferHandle ldr_h, hdr_h;
      FrameSettings settings{.scene = *live,
                             .width = extent.width,
                             .height = extent.height,
                             .debug_view = uint32_t(view),
                             .live = live};
      try {
        graph = renderer.build_live(
            settings,
            [&](RenderGraph& g, const FrameGraph& f) {
              swap_handle = g.import_swapchain_image(
                  "swapchain",
                  {.width = extent.width, .height = extent.height, .format = window.format()});
              add_present_pass(g, f.ldr, swap_handle);
              if (ui) ui->add_pass(g, swap_handle);
              ldr_h = g.import_buffer("screenshot", {pixels * 4});
              add_readback_pass(g, swap_handle, ldr_h, [&] { return capture; });
              hdr_h = g.import_buffer("screenshot hdr", {pixels * 8});
              add_readback_pass(g, f.hdr, hdr_h, [&] { return capture; });
            },
            [&](GpuGraph& gpu) {
              gpu.bind_import(swap_handle, window.images()[0]);
              gpu.bind_import(ldr_h, *ldr_readback);
              gpu.bind_import(hdr_h, *hdr_readback);
            });
      } catch (const IoError& e) {
        std::fprintf(stderr, "nimbus: %s\n", e.what());
        *live = defaults;
        continue;
      }
      timer = std::make_unique<PassTimer>(context, uint32_t(graph->gpu->graph().passes().size()));
      graph->gpu->set_pass_hook(timer->hook(*graph->gpu));
      built_key = key;
      built_generation = window.generation();
      graph_frame = 0;
      if (ui) ui->sync_framebuffers();
    }

    uint32_t index = 0;
    if (!window.acquire(index)) continue;
    // Copy the frame to the host only when it is saved.
    capture = shot.pending ||
              (options.frames && frame + 1 == options.frames && !options.screenshot.empty());
    graph->gpu->bind_import(swap_handle, window.images()[index]);
    if (ui) ui->set_image_index(index);
    VkCommandBuffer cmd = commands.begin();
    timer->begin_frame(cmd, graph_frame);
    graph->gpu->record(cmd, graph_frame);
    timer->end_frame(cmd);
    timer->submitted();
    commands.submit_and_wait(window.image_available(), window.render_finished(index));
    window.present(index, window.render_finished(index));
    renderer.textures_ready();
    for (FrameTiming& t : timer->collect()) {
      frame_history.push_back(t.gpu_ms);
      if (frame_history.size() > 120) frame_history.pop_front();
      last_timings = {std::move(t)};
    }
    ++graph_frame;
    ++frame;
    if (capture) {
      save_screenshot(shot.path, *ldr_readback, *hdr_readback, extent.width, extent.height,
                      window.format());
      shot.pending = false;
    }
  }
  vkDeviceWaitIdle(context.device());
  return exit_status(context);
}

}  // namespace nimbus
