// nimbus demo: fly through the clouds and tune them live. A GLFW window presents the render
// graph's frame (through a blit pass) with Dear ImGui over it; every scene key has a widget,
// generated from the scene key table; timings come from the same PassTimer as `profile`.
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <optional>

#include "app/commands.h"
#include "app/soak_script.h"
#include "io/image_writer.h"
#include "passes/present_pass.h"
#include "passes/readback_pass.h"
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

// What the user controls, shown and edited by the panels.
struct DemoState {
  std::shared_ptr<Scene> live;
  Scene defaults;
  int view = 0;
  bool paused = false, orbit = false;
  float time_of_day = 14.0f;
  char scene_path[512] = "scene.json";
  Screenshot shot;
  std::deque<double> frame_history;
  std::vector<FrameTiming> last_timings;
};

// The test hooks: a resize and a minimise/restore in the middle of a run.
struct TestHooks {
  uint32_t resize_frame = 0, resize_w = 0, resize_h = 0;
  int minimize_at = -1;
  int restore_in = -1;
};

// Mouse and key state carried between frames.
struct InputState {
  double last_time = 0, last_x = 0, last_y = 0;
  bool o_was = false, p_was = false, f12_was = false;
};

// The graph the window's frames run, and what it was built for.
struct DemoGraph {
  ImageHandle swapchain;
  BufferHandle ldr, hdr;  // screenshot readbacks
  std::string key;
  uint32_t generation = 0;
  bool capture = false;  // this frame is saved as a screenshot
  uint32_t builds = 0;   // how often the graph was (re)built
};

// The resident set of this process, from /proc/self/statm (0 where there is no /proc).
uint64_t resident_kib() {
  unsigned long pages_total = 0, pages_resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%lu %lu", &pages_total, &pages_resident) != 2) pages_resident = 0;
  std::fclose(f);
  return uint64_t(pages_resident) * uint64_t(sysconf(_SC_PAGESIZE)) / 1024;
}

// `--soak SEED`: applies the script's events and counts what they did, for the soak test.
struct SoakRun {
  SoakScript script;
  uint32_t base_width, base_height;
  std::vector<std::string> scenes = embedded_scene_names();
  std::vector<std::string> sets;  // --set, over every scene loaded
  uint32_t resizes = 0, minimises = 0, reloads = 0, returns = 0;
  uint32_t skipped_frames = 0;      // frames drawn into no image (minimised)
  uint32_t reported_minimised = 0;  // frames the window itself reported minimised
  std::vector<uint64_t> resident;   // KiB at each cycle's sample
  std::vector<uint64_t> device;     // device memory KiB in use at each cycle's sample

  SoakRun(uint32_t seed, uint32_t w, uint32_t h, std::vector<std::string> overrides)
      : script(seed, uint32_t(embedded_scene_names().size())),
        base_width(w),
        base_height(h),
        sets(std::move(overrides)) {}

  void apply(uint64_t frame, GLFWwindow* window, TestHooks& hooks, DemoState& state) {
    const SoakEvent e = script.at(frame);
    switch (e.kind) {
      case SoakEvent::None:
        break;
      case SoakEvent::BackToBase:
        glfwSetWindowSize(window, int(base_width), int(base_height));
        *state.live = state.defaults;
        ++returns;
        break;
      case SoakEvent::SampleMemory:
        resident.push_back(resident_kib());
        device.push_back(Allocator::process_bytes_in_use() / 1024);
        break;
      case SoakEvent::Resize:
        glfwSetWindowSize(window, int(e.width), int(e.height));
        ++resizes;
        break;
      case SoakEvent::Minimise:
        if (hooks.restore_in <= 0) {  // not minimised now: minimise again
          hooks.restore_in = -1;
          hooks.minimize_at = int(frame);
          ++minimises;
        }
        break;
      case SoakEvent::LoadScene:
        *state.live = resolve_scene(scenes[e.scene], sets);
        ++reloads;
        break;
    }
  }

  void report(uint64_t frames, const Window& window, const DemoGraph& graph) const {
    std::printf(
        "soak: %llu frames, %u resizes, %u minimises, %u scene reloads, %u returns to base; "
        "%u swapchains, %u graph builds, %u minimised frames, %u reported by the window\n",
        static_cast<unsigned long long>(frames), resizes, minimises, reloads, returns,
        window.generation(), graph.builds, skipped_frames, reported_minimised);
    std::printf("soak: resident KiB at each cycle's sample:");
    for (uint64_t kib : resident) std::printf(" %llu", static_cast<unsigned long long>(kib));
    std::printf("\nsoak: device memory KiB at each cycle's sample:");
    for (uint64_t kib : device) std::printf(" %llu", static_cast<unsigned long long>(kib));
    std::printf("\n");
    std::fflush(stdout);
  }
};

// Mouse-look (right button), WASD/QE fly (Shift faster, Ctrl slower), O orbit, Alt + left drag
// moves the sun, P pauses time and wind, F12 screenshot, Esc quits.
void handle_input(GLFWwindow* w, bool ui_mouse, bool ui_keys, bool advance_time, InputState& in,
                  DemoState& state) {
  Scene& live = *state.live;
  const double now = glfwGetTime();
  const float dt = float(std::min(now - in.last_time, 0.1));
  in.last_time = now;
  double mx, my;
  glfwGetCursorPos(w, &mx, &my);
  if (!ui_mouse && glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
    live.camera.yaw_deg += float(mx - in.last_x) * 0.15f;
    live.camera.pitch_deg =
        std::clamp(live.camera.pitch_deg - float(my - in.last_y) * 0.15f, -89.0f, 89.0f);
  }
  if (!ui_mouse && glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
      glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS) {
    live.sun.azimuth_deg += float(mx - in.last_x) * 0.2f;
    live.sun.elevation_deg =
        std::clamp(live.sun.elevation_deg - float(my - in.last_y) * 0.2f, -10.0f, 90.0f);
  }
  in.last_x = mx;
  in.last_y = my;
  if (!ui_keys) {
    float speed = 200.0f;  // m/s
    if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS) speed *= 10;
    if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS) speed *= 0.1f;
    glm::vec3 forward = compass_direction(live.camera.yaw_deg, 0);
    glm::vec3 right = compass_direction(live.camera.yaw_deg + 90, 0);
    glm::vec3 move(0);
    if (glfwGetKey(w, GLFW_KEY_W) == GLFW_PRESS) move += forward;
    if (glfwGetKey(w, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
    if (glfwGetKey(w, GLFW_KEY_D) == GLFW_PRESS) move += right;
    if (glfwGetKey(w, GLFW_KEY_A) == GLFW_PRESS) move -= right;
    live.camera.east_km += move.x * speed * dt / 1000.0f;
    live.camera.north_km -= move.z * speed * dt / 1000.0f;
    if (glfwGetKey(w, GLFW_KEY_E) == GLFW_PRESS) live.camera.altitude_m += speed * dt;
    if (glfwGetKey(w, GLFW_KEY_Q) == GLFW_PRESS)
      live.camera.altitude_m = std::max(0.0f, live.camera.altitude_m - speed * dt);
    bool o = glfwGetKey(w, GLFW_KEY_O) == GLFW_PRESS, p = glfwGetKey(w, GLFW_KEY_P) == GLFW_PRESS,
         f12 = glfwGetKey(w, GLFW_KEY_F12) == GLFW_PRESS;
    if (o && !in.o_was) state.orbit = !state.orbit;
    if (p && !in.p_was) state.paused = !state.paused;
    if (f12 && !in.f12_was) state.shot.pending = true;
    in.o_was = o, in.p_was = p, in.f12_was = f12;
    if (glfwGetKey(w, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(w, 1);
  }
  if (state.orbit) live.camera.yaw_deg += 10.0f * dt;
  if (!state.paused && advance_time) live.time_s += dt;
}

// The panels: scene file, every scene key, debug view, timing.
void draw_panels(const Context& context, const Window& window, DemoState& state) {
  Scene* live = state.live.get();
  const Scene& defaults = state.defaults;
  int& view = state.view;
  bool& paused = state.paused;
  bool& orbit = state.orbit;
  float& time_of_day = state.time_of_day;
  char(&scene_path)[sizeof state.scene_path] = state.scene_path;
  Screenshot& shot = state.shot;
  const std::deque<double>& frame_history = state.frame_history;
  const std::vector<FrameTiming>& last_timings = state.last_timings;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(440, float(window.extent().height) - 20), ImGuiCond_FirstUseEver);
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
}

// Whether the test hooks want this frame skipped (minimised: nothing to draw into).
bool apply_test_hooks(GLFWwindow* w, uint64_t frame, TestHooks& hooks) {
  if (hooks.resize_w && frame == hooks.resize_frame)
    glfwSetWindowSize(w, int(hooks.resize_w), int(hooks.resize_h));
  if (hooks.minimize_at >= 0 && frame == uint64_t(hooks.minimize_at) && hooks.restore_in < 0) {
    glfwIconifyWindow(w);
    hooks.restore_in = 3;
  }
  if (hooks.restore_in <= 0) return false;
  --hooks.restore_in;
  glfwWaitEventsTimeout(0.01);
  if (hooks.restore_in == 0) glfwRestoreWindow(w);
  return true;
}

// (Re)builds the graph when the scene's structure, the view or the window size changed: the
// frame, a blit into the swapchain image, the UI over it and the screenshot readbacks. The
// persistent textures stay in the renderer's store, so a rebuild re-makes only what changed.
// Returns false (and restores the default scene) when the scene cannot be built.
bool ensure_graph(Renderer& renderer, Window& window, UiLayer* ui, DemoState& state, DemoGraph& g) {
  const VkExtent2D extent = window.extent();
  std::string key = structure_key(*state.live, uint32_t(state.view)) +
                    std::to_string(extent.width) + "x" + std::to_string(extent.height);
  FrameRunner& runner = renderer.runner();
  if (runner.built() && key == g.key && g.generation == window.generation()) return true;
  runner.reset();
  const FrameSettings settings{.scene = *state.live,
                               .width = extent.width,
                               .height = extent.height,
                               .debug_view = uint32_t(state.view),
                               .live = state.live};
  try {
    AssembledFrame a = renderer.assemble(settings);
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    g.swapchain = a.graph.import_swapchain_image(
        "swapchain", {.width = extent.width, .height = extent.height, .format = window.format()});
    add_present_pass(a.graph, a.frame.ldr, g.swapchain);
    if (ui) ui->add_pass(a.graph, g.swapchain);
    // Copied to the host only on frames that save a screenshot.
    g.ldr = a.buffers.readback(a.graph, "screenshot", pixels * 4);
    add_readback_pass(a.graph, g.swapchain, g.ldr, [&g] { return g.capture; });
    g.hdr = a.buffers.readback(a.graph, "screenshot hdr", pixels * 8);
    add_readback_pass(a.graph, a.frame.hdr, g.hdr, [&g] { return g.capture; });
    runner.build(std::move(a.graph), std::move(a.buffers), {.timing = true},
                 [&](GpuGraph& gpu) { gpu.bind_import(g.swapchain, window.images()[0]); });
  } catch (const IoError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    *state.live = state.defaults;
    return false;
  }
  g.key = key;
  g.generation = window.generation();
  ++g.builds;
  if (ui) ui->sync_framebuffers();
  return true;
}

// Runs the built graph into the next swapchain image and presents it; keeps the frame's timings
// and saves the screenshot when `capture`. False when the swapchain had no image to give.
bool present_frame(Renderer& renderer, Window& window, UiLayer* ui, bool capture, DemoGraph& g,
                   DemoState& state) {
  uint32_t index = 0;
  if (!window.acquire(index)) return false;
  g.capture = capture;
  FrameRunner& runner = renderer.runner();
  runner.gpu().bind_import(g.swapchain, window.images()[index]);
  if (ui) ui->set_image_index(index);
  runner.run_frame(window.image_available(), window.render_finished(index));
  window.present(index, window.render_finished(index));
  for (FrameTiming& t : runner.collect_timings()) {
    state.frame_history.push_back(t.gpu_ms);
    if (state.frame_history.size() > 120) state.frame_history.pop_front();
    state.last_timings = {std::move(t)};
  }
  if (capture) {
    const VkExtent2D extent = window.extent();
    save_screenshot(state.shot.path, runner.buffers()[g.ldr], runner.buffers()[g.hdr], extent.width,
                    extent.height, window.format());
    state.shot.pending = false;
  }
  return true;
}

// What the options say, checked before a window opens (bad input exits 2).
struct DemoSetup {
  Scene scene;
  TestHooks hooks;
  PresentMode mode = PresentMode::Fifo;
};

DemoSetup check_options(const DemoOptions& options) {
  DemoSetup setup;
  setup.hooks.minimize_at = options.minimize_at;
  try {
    if (options.soak >= 0 && options.frames == 0)
      throw InputError("--soak runs a fixed number of frames: give --frames N");
    setup.scene = resolve_scene(options.scene, options.sets);
    if (!options.screenshot.empty()) check_output_path(options.screenshot);
    if (!options.resize_at.empty() &&
        std::sscanf(options.resize_at.c_str(), "%u:%ux%u", &setup.hooks.resize_frame,
                    &setup.hooks.resize_w, &setup.hooks.resize_h) != 3)
      throw InputError("--resize-at wants FRAME:WIDTHxHEIGHT, not '" + options.resize_at + "'");
  } catch (const SceneError& e) {
    throw InputError(e.what());
  } catch (const IoError& e) {
    throw InputError(e.what());
  }
  setup.mode = options.present == "mailbox"     ? PresentMode::Mailbox
               : options.present == "immediate" ? PresentMode::Immediate
                                                : PresentMode::Fifo;
  return setup;
}

}  // namespace

int run_demo(const DemoOptions& options) {
  DemoSetup setup = check_options(options);
  WindowSystem windows;
  Context context({.validation = options.gpu.validation,
                   .device_name = options.gpu.device,
                   .instance_extensions = windows.instance_extensions(),
                   .swapchain = true});
  {
    // The window's first frame (and its screenshot readbacks: 4 + 8 bytes a pixel) must fit;
    // checked before the window opens, with a renderer of its own, so that the one below is
    // still made after the window and destroyed before it.
    Renderer planner(context);
    check_frame_limits(
        planner,
        {.frame = {.scene = setup.scene, .width = options.width, .height = options.height},
         .output = FrameOutput::Hdr},
        size_flags(options.width, options.height), uint64_t(options.width) * options.height * 4);
  }
  Window window(context, options.width, options.height, "Nimbus", setup.mode);
  Renderer renderer(context);
  std::unique_ptr<UiLayer> ui;
  if (!options.no_ui) ui = std::make_unique<UiLayer>(context, window);

  DemoState state;
  state.live = std::make_shared<Scene>(setup.scene);
  state.defaults = setup.scene;
  state.shot = {options.screenshot.empty() ? "nimbus-demo.png" : options.screenshot, false};
  InputState input;
  input.last_time = glfwGetTime();
  DemoGraph graph;
  std::optional<SoakRun> soak;
  if (options.soak >= 0)
    soak.emplace(uint32_t(options.soak), options.width, options.height, options.sets);
  uint64_t frame = 0, soak_frame = ~0ull;
  while (!window.should_close() && (options.frames == 0 || frame < options.frames)) {
    glfwPollEvents();
    if (soak && soak_frame != frame) {  // once per frame, not per retry of a frame
      soak_frame = frame;
      soak->apply(frame, window.handle(), setup.hooks, state);
      if (window.minimised()) ++soak->reported_minimised;
    }
    if (apply_test_hooks(window.handle(), frame, setup.hooks)) {
      if (soak) ++soak->skipped_frames;
      ++frame;  // count the minimised frame so the run still ends
      continue;
    }
    if (!window.ensure_swapchain()) {
      glfwWaitEventsTimeout(0.05);
      continue;
    }
    const bool imgui = ui && ImGui::GetCurrentContext();
    handle_input(window.handle(), imgui && ImGui::GetIO().WantCaptureMouse,
                 imgui && ImGui::GetIO().WantCaptureKeyboard, !options.frames, input, state);
    if (ui) {
      ui->new_frame();
      draw_panels(context, window, state);
      ui->end_frame();
    }
    if (!ensure_graph(renderer, window, ui.get(), state, graph)) continue;
    // Copy the frame to the host only when it is saved.
    const bool capture = state.shot.pending || (options.frames && frame + 1 == options.frames &&
                                                !options.screenshot.empty());
    if (present_frame(renderer, window, ui.get(), capture, graph, state)) ++frame;
  }
  renderer.runner().reset();
  if (soak) soak->report(frame, window, graph);
  return exit_status(context);
}

}  // namespace nimbus
