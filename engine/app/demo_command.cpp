// nimbus demo: fly through the clouds and author them live. A GLFW window presents the render
// graph's frame (through a blit pass) with Dear ImGui over it (demo_panels.cpp: every scene key
// has a widget, generated from the scene key table; timings come from the same PassTimer as
// `profile`); input goes through one InputDevice, fed by GLFW or a test's --input script, to
// the handler of the binding table (demo_input.cpp).
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "app/commands.h"
#include "app/demo_input.h"
#include "app/demo_painter.h"
#include "app/demo_panels.h"
#include "app/demo_state.h"
#include "app/soak_script.h"
#include "io/image_writer.h"
#include "passes/present_pass.h"
#include "passes/readback_pass.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"
#include "timing/capture_files.h"
#include "ui/input_script.h"
#include "ui/ui_layer.h"
#include "vk/context.h"
#include "window/input_device.h"
#include "window/window.h"

namespace nimbus {
namespace {

namespace fs = std::filesystem;

// Everything the graph is built from: any change rebuilds it. Camera, time and the sun are read
// every frame instead (make_frame_params), so flying and the time of day keep the temporal history.
std::string structure_key(Scene s, uint32_t view) {
  s.camera = {};
  s.time_s = 0;
  s.sun.elevation_deg = s.sun.azimuth_deg = 0;
  return scene_to_json(s) + std::to_string(view);
}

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

// The test hooks: a resize and a minimise/restore in the middle of a run.
struct TestHooks {
  uint32_t resize_frame = 0, resize_w = 0, resize_h = 0;
  int minimize_at = -1;
  int restore_in = -1;
};

// The graph the window's frames run, and what it was built for.
struct DemoGraph {
  ImageHandle swapchain;
  BufferHandle ldr, hdr;  // screenshot readbacks
  BufferHandle counters;  // the cloud pass's work, read back every frame
  BufferHandle weather;   // the weather map (RGBA8), read back when the painter opens
  VkExtent2D weather_size{};
  bool read_weather = false;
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
  const Painter& painter = state.painter;
  std::string key =
      structure_key(*state.live, uint32_t(state.view)) + std::to_string(extent.width) + "x" +
      std::to_string(extent.height) +
      (painter.painted ? " painted " + std::to_string(painter.painted_generation) : "");
  FrameRunner& runner = renderer.runner();
  if (runner.built() && key == g.key && g.generation == window.generation()) return true;
  runner.reset();
  const FrameSettings settings{.scene = *state.live,
                               .width = extent.width,
                               .height = extent.height,
                               .debug_view = uint32_t(state.view),
                               .live = state.live,
                               .painted_weather = painter.painted};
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
    g.counters = a.buffers.readback(a.graph, "counters", sizeof(gpu::CloudCounters));
    add_buffer_readback_pass(a.graph, a.frame.counters, g.counters);
    // The weather map, for the painter to start from: copied only when it asks.
    const ImageHandle weather{uint32_t(a.graph.find_resource("weather map"))};
    const ImageDesc weather_desc = a.graph.resource(weather.index).image;
    g.weather_size = {weather_desc.width, weather_desc.height};
    g.weather = a.buffers.readback(a.graph, "weather map readback",
                                   VkDeviceSize(weather_desc.width) * weather_desc.height * 4);
    add_readback_pass(a.graph, weather, g.weather, [&g] { return g.read_weather; });
    runner.build(std::move(a.graph), std::move(a.buffers), {.timing = true},
                 [&](GpuGraph& gpu) { gpu.bind_import(g.swapchain, window.images()[0]); });
  } catch (const IoError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    *state.live = state.defaults;
    return false;
  } catch (const SceneError& e) {  // a clouds.profiles table typed in that is not there or bad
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
  g.read_weather = state.painter.want_map;
  FrameRunner& runner = renderer.runner();
  runner.gpu().bind_import(g.swapchain, window.images()[index]);
  if (ui) ui->set_image_index(index);
  runner.run_frame(window.image_available(), window.render_finished(index));
  window.present(index, window.render_finished(index));
  for (FrameTiming& t : runner.collect_timings()) {
    state.timings.push_back(std::move(t));
    if (state.timings.size() > DemoState::k_timing_history) state.timings.pop_front();
  }
  std::memcpy(&state.counters, runner.buffers()[g.counters].mapped(), sizeof state.counters);
  if (g.read_weather) {
    Rgba8Image map{g.weather_size.width, g.weather_size.height, {}};
    map.pixels.resize(size_t(map.width) * map.height * 4);
    std::memcpy(map.pixels.data(), runner.buffers()[g.weather].mapped(), map.pixels.size());
    state.painter.canvas.reset(std::move(map));
    state.painter.want_map = false;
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
  InputScript script;  // --input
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
    if (!options.input.empty()) setup.script = InputScript::load(options.input);
  } catch (const InputScriptError& e) {
    throw InputError(e.what());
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
  InputDevice input;
  input.install(window.handle());  // before Dear ImGui's backend, which chains to it
  Renderer renderer(context);
  std::unique_ptr<UiLayer> ui;
  if (!options.no_ui) ui = std::make_unique<UiLayer>(context, window);

  DemoState state;
  state.live = std::make_shared<Scene>(setup.scene);
  state.defaults = setup.scene;
  state.scene_name = options.scene.empty() ? "cumulus" : fs::path(options.scene).stem().string();
  {
    const std::vector<std::string> names = embedded_scene_names();
    const auto shipped = std::find(names.begin(), names.end(), state.scene_name);
    if (shipped != names.end() && !fs::is_regular_file(options.scene))
      state.preset = int(shipped - names.begin());
  }
  state.shot = {options.screenshot.empty() ? "nimbus-demo.png" : options.screenshot, false};
  DemoGraph graph;
  std::optional<SoakRun> soak;
  if (options.soak >= 0)
    soak.emplace(uint32_t(options.soak), options.width, options.height, options.sets);
  const bool scripted = !setup.script.empty();
  double last_time = glfwGetTime(), frame_ms = 0;
  uint64_t frame = 0, soak_frame = ~0ull, script_frame = ~0ull;
  while (!window.should_close() && (options.frames == 0 || frame < options.frames)) {
    glfwPollEvents();
    if (script_frame != frame) {  // once per frame, not per retry of a frame
      script_frame = frame;
      for (const std::string& command : setup.script.apply(frame, input)) {
        if (command.rfind("preset ", 0) == 0) load_preset(state, command.substr(7));
        if (command == "print panel") state.print_panel = true;
        if (command == "print painter") state.painter.print_rect = true;
        if (command.rfind("save-weather ", 0) == 0) save_painted_weather(state, command.substr(13));
        if (command.rfind("save-scene ", 0) == 0) save_scene_as(state, command.substr(11));
        if (command.rfind("brush ", 0) == 0) {
          Brush& b = state.painter.brush;
          std::sscanf(command.c_str() + 6, "%d %f %f %f %f", &b.channel, &b.radius, &b.strength,
                      &b.softness, &b.value);
        }
      }
    }
    for (const std::string& path : input.dropped()) load_dropped_file(state, path);
    if (soak && soak_frame != frame) {
      soak_frame = frame;
      soak->apply(frame, window.handle(), setup.hooks, state);
      if (window.minimised()) ++soak->reported_minimised;
    }
    if (apply_test_hooks(window.handle(), frame, setup.hooks)) {
      if (soak) ++soak->skipped_frames;
      input.end_frame();
      ++frame;  // count the minimised frame so the run still ends
      continue;
    }
    if (!window.ensure_swapchain()) {
      input.end_frame();
      glfwWaitEventsTimeout(0.05);
      continue;
    }
    const double now = glfwGetTime();
    const float dt = float(std::min(now - last_time, 0.1));
    frame_ms = frame_ms == 0 ? dt * 1e3 : 0.9 * frame_ms + 0.1 * dt * 1e3;
    last_time = now;
    const bool imgui = ui && ImGui::GetCurrentContext();
    handle_input(window.handle(), input,
                 {.ui_mouse = imgui && ImGui::GetIO().WantCaptureMouse,
                  .ui_keys = imgui && ImGui::GetIO().WantCaptureKeyboard},
                 dt, !options.frames, state);
    if (ui) {
      ui->new_frame(scripted ? &input : nullptr);
      draw_demo_ui(context, window, ui->scale(), state);
      draw_painter(ui->scale(), state);
      ui->end_frame();
    }
    input.end_frame();
    Painter& painter = state.painter;
    if (painter.open && !painter.canvas.loaded()) painter.want_map = true;
    if (painter.canvas.loaded() && painter.canvas.generation() != painter.painted_generation) {
      painter.painted = std::make_shared<Rgba8Image>(painter.canvas.map());
      painter.painted_generation = painter.canvas.generation();
    }
    if (frame % 15 == 0) {
      char title[256];
      std::snprintf(title, sizeof title, "Nimbus - %s - %.1f ms", state.scene_name.c_str(),
                    frame_ms);
      glfwSetWindowTitle(window.handle(), title);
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
