// nimbus: the command-line front end. Parses flags with CLI11 and dispatches to a subcommand;
// turns every error into one line on stderr and an exit code (see app/commands.h).
#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "app/commands.h"
#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "io/scene.h"
#include "renderer/frame_params.h"
#include "vk/check.h"
#include "vk/env_switch.h"
#include "vk/fault_injection.h"
#include "vk/gpu_wait.h"

namespace {

// Option text as a message shows it: one line, at most 40 characters.
std::string shown(const std::string& text) {
  std::string out;
  for (unsigned char c : text.substr(0, 40)) out += std::isprint(c) ? char(c) : '?';
  return text.size() > 40 ? out + "..." : out;
}

// A whole number from `min` to `max`. (CLI11's Range says "Value abc not in range" for text
// that is no number at all.)
CLI::Validator whole_number(long long min, long long max) {
  const std::string range = std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const size_t sign = text.size() > 1 && text[0] == '-' ? 1 : 0;
        const bool digits =
            sign < text.size() && text.find_first_not_of("0123456789", sign) == std::string::npos;
        if (!digits) return "'" + shown(text) + "' is not a whole number (" + range + ")";
        errno = 0;
        const long long v = std::strtoll(text.c_str(), nullptr, 10);
        if (errno == ERANGE || v < min || v > max) return shown(text) + " is outside " + range;
        return {};
      },
      "in [" + std::to_string(min) + " - " + std::to_string(max) + "]");
}

// An empty value would silently mean the option's default (--scene '': cumulus, --noise '':
// bake); every option that takes a value refuses it.
void refuse_empty_values(CLI::App& app) {
  const CLI::Validator not_empty(
      [](std::string& text) -> std::string { return text.empty() ? "the value is empty" : ""; },
      "");
  for (CLI::App* command : app.get_subcommands({}))
    for (CLI::Option* option : command->get_options())
      if (option->get_items_expected_max() > 0) option->check(not_empty);
}

void add_gpu_options(CLI::App& command, nimbus::GpuOptions& gpu) {
  command.add_flag("--validation", gpu.validation,
                   "Khronos validation + synchronization validation (also NIMBUS_VALIDATION=1); "
                   "exit code 3 if it reports anything");
  command.add_option("--device", gpu.device,
                     "use the Vulkan device whose name contains this text (also NIMBUS_DEVICE)");
}

// --width and --height, 1 (or `min`) to 16384 pixels.
void add_size_options(CLI::App& command, uint32_t& width, uint32_t& height, const char* what,
                      uint32_t min = 1) {
  command.add_option("--width", width, std::string(what) + " width in pixels")
      ->check(whole_number(min, 16384))
      ->capture_default_str();
  command.add_option("--height", height, std::string(what) + " height in pixels")
      ->check(whole_number(min, 16384))
      ->capture_default_str();
}

// --set KEY=VALUE, repeatable: any scene key over the scene file, applied in command-line order
// with the same checks and messages as the key in a file.
void add_set_option(CLI::App& command, std::vector<std::string>& sets, const std::string& what) {
  command
      .add_option_function<std::string>(
          "--set", [&sets](const std::string& item) { sets.push_back(item); },
          "set a scene key " + what +
              ", e.g. --set clouds.coverage=0.3 (repeatable; every key "
              "is listed by `nimbus scene-keys`)")
      ->type_name("KEY=VALUE")
      ->trigger_on_parse()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

// A flag that is short for `--set KEY=VALUE`, in the same command-line order.
void add_set_alias(CLI::App& command, std::vector<std::string>& sets, const std::string& flag,
                   const std::string& item, const std::string& help) {
  command
      .add_flag_callback(
          flag, [&sets, item] { sets.push_back(item); }, help + " (--set " + item + ")")
      ->trigger_on_parse();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nimbus;
  CLI::App app{"Nimbus: real-time volumetric clouds on Vulkan compute", "nimbus"};
  app.require_subcommand(1);

  RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "render frames offscreen and save the last");
  render_cmd->add_option("--scene", render.scene,
                         "scene JSON file, or a shipped scene's name (default: cumulus)");
  add_size_options(*render_cmd, render.width, render.height, "image");
  render_cmd->add_option("--frames", render.frames, "frames to render; the last one is saved")
      ->check(whole_number(1, 100000))
      ->capture_default_str();
  render_cmd
      ->add_option("--out", render.out,
                   ".png (tonemapped 8-bit sRGB) or .exr (linear half RGBA); a name with %d "
                   "(printf style, e.g. frame_%04d.png) writes every frame")
      ->capture_default_str();
  render_cmd
      ->add_option("--debug-view", render.debug_view, "show an intermediate instead of the picture")
      ->check(CLI::IsMember(debug_view_names()))
      ->capture_default_str();
  render_cmd->add_option("--noise", render.noise,
                         "folder of noise volumes saved by bake-noise (default: bake them)");
  render_cmd->add_flag("--no-aliasing", render.no_aliasing,
                       "give every transient image its own memory");
  render_cmd->add_flag("--print-plan", render.print_plan, "print the compiled render graph");
  add_set_option(*render_cmd, render.sets, "after the scene file");
  add_set_alias(*render_cmd, render.sets, "--no-temporal", "temporal.enabled=false",
                "trace every pixel every frame (no quarter resolution, no reprojection)");
  add_set_alias(*render_cmd, render.sets, "--no-jitter", "march.jitter=false",
                "do not jitter the ray start per frame");
  add_set_alias(*render_cmd, render.sets, "--no-god-rays", "god_rays.enabled=false",
                "no crepuscular rays");
  add_gpu_options(*render_cmd, render.gpu);

  ProfileOptions profile;
  CLI::App* profile_cmd = app.add_subcommand("profile", "time every render-graph pass");
  profile_cmd->add_option("--scene", profile.scene, "scene JSON file or shipped scene name");
  add_size_options(*profile_cmd, profile.width, profile.height, "image");
  profile_cmd->add_option("--frames", profile.frames, "frames measured")
      ->check(whole_number(1, 100000))
      ->capture_default_str();
  profile_cmd->add_option("--warmup", profile.warmup, "frames rendered before measuring")
      ->check(whole_number(0, 10000))
      ->capture_default_str();
  profile_cmd->add_option("--csv", profile.csv, "write one row per pass per frame");
  profile_cmd->add_option("--trace", profile.trace,
                          "write a Chrome trace-event JSON file (Perfetto, chrome://tracing)");
  add_set_option(*profile_cmd, profile.sets, "after the scene file");
  add_set_alias(*profile_cmd, profile.sets, "--no-temporal", "temporal.enabled=false",
                "trace every pixel every frame");
  add_gpu_options(*profile_cmd, profile.gpu);

  BenchOptions bench;
  CLI::App* bench_cmd =
      app.add_subcommand("bench", "the thesis's benchmark: 3 views x optimisation configurations");
  add_size_options(*bench_cmd, bench.width, bench.height, "image");
  bench_cmd->add_option("--frames", bench.frames, "frames measured per cell (median)")
      ->check(whole_number(1, 10000))
      ->capture_default_str();
  bench_cmd->add_option("--warmup", bench.warmup, "frames rendered before measuring each cell")
      ->check(whole_number(0, 1000))
      ->capture_default_str();
  bench_cmd
      ->add_option("--rounds", bench.rounds,
                   "measure the whole matrix this many times, interleaved; each cell keeps "
                   "its fastest median (shields the ratios from a busy machine)")
      ->check(whole_number(1, 100))
      ->capture_default_str();
  bench_cmd->add_option("--resolutions", bench.resolutions, "resolutions of the per-pass table")
      ->capture_default_str();
  bench_cmd
      ->add_option("--out-dir", bench.out_dir,
                   "folder for bench.md, bench.csv, memory.csv, speedups.svg, fetch_fraction.svg")
      ->capture_default_str();
  add_set_option(*bench_cmd, bench.sets,
                 "in every benchmark view (not the switches the configurations set)");
  add_gpu_options(*bench_cmd, bench.gpu);

  DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand("demo", "fly through the clouds and tune them live");
  demo_cmd->add_option("--scene", demo.scene, "scene JSON file or shipped scene name");
  add_size_options(*demo_cmd, demo.width, demo.height, "window", 64u);
  demo_cmd->add_option("--present", demo.present, "swapchain present mode")
      ->check(CLI::IsMember({"fifo", "mailbox", "immediate"}))
      ->capture_default_str();
  demo_cmd->add_option("--frames", demo.frames, "exit after this many frames (0: when closed)")
      ->check(whole_number(0, 4294967295))
      ->capture_default_str();
  demo_cmd->add_option("--screenshot", demo.screenshot,
                       "after the last frame (and on F12), save the presented image (.png) or "
                       "the frame's linear HDR (.exr)");
  demo_cmd->add_flag("--no-ui", demo.no_ui, "hide the panels");
  add_set_option(*demo_cmd, demo.sets, "after the scene file");
  demo_cmd->add_option("--resize-at", demo.resize_at, "FRAME:WxH, resize the window then (tests)");
  demo_cmd
      ->add_option("--minimize-at", demo.minimize_at,
                   "minimise the window at this frame and restore it 3 frames later (tests)")
      ->check(whole_number(0, 2147483647));
  demo_cmd
      ->add_option("--soak", demo.soak,
                   "SEED: drive random resizes, minimises and scene reloads for --frames N, and "
                   "print the counts and the resident memory (tests)")
      ->check(whole_number(0, 4294967295));
  demo_cmd->add_option("--input", demo.input,
                       "FILE: key, mouse and drop events to replay, one per line (tests)");
  add_gpu_options(*demo_cmd, demo.gpu);

  BakeNoiseOptions bake;
  CLI::App* bake_cmd = app.add_subcommand("bake-noise", "bake the noise volumes and save them");
  bake_cmd->add_option("--out", bake.out, "folder to write base.nvol, detail.nvol, noise2d.nvol")
      ->required();
  add_gpu_options(*bake_cmd, bake.gpu);

  CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "PSNR, RMSE and largest error of image B against reference A (EXR or PNG)");
  compare_cmd->add_option("A", compare.a, "reference image (.exr or .png)")->required();
  compare_cmd->add_option("B", compare.b, "image to compare with it")->required();
  compare_cmd
      ->add_option("--space", compare.space,
                   "linear: RGB radiance (PNG decoded from sRGB); display: sRGB as shown (EXR "
                   "through the tonemap curve)")
      ->check(CLI::IsMember({"linear", "display"}))
      ->capture_default_str();
  compare_cmd
      ->add_option("--peak", compare.peak,
                   "PSNR peak (default: A's largest value; 1 in display space)")
      ->check(CLI::PositiveNumber);
  compare_cmd
      ->add_option("--exposure", compare.exposure, "an EXR's exposure before the display curve")
      ->check(CLI::Range(0.01f, 100.0f))
      ->capture_default_str();
  compare_cmd->add_option("--diff", compare.diff, "write a heat map of the error (.png)");
  compare_cmd->add_option("--min-psnr", compare.min_psnr, "exit 1 when the PSNR is below this (dB)")
      ->check(CLI::NonNegativeNumber);

  ReferenceOptions reference;
  CLI::App* reference_cmd = app.add_subcommand(
      "reference", "path-trace the scene's clouds (the ground truth of the real-time model)");
  reference_cmd->add_option("--scene", reference.scene, "scene JSON file or shipped scene name");
  add_size_options(*reference_cmd, reference.width, reference.height, "image");
  reference_cmd->add_option("--spp", reference.spp, "samples a pixel to add")
      ->check(whole_number(1, k_max_reference_spp))
      ->capture_default_str();
  reference_cmd
      ->add_option("--max-bounces", reference.max_bounces,
                   "scattering events a path may have (1: single scattering)")
      ->check(whole_number(1, 1024))
      ->capture_default_str();
  reference_cmd->add_option("--out", reference.out, "linear float .exr with its sample count")
      ->capture_default_str();
  reference_cmd->add_option("--png", reference.png,
                            "also write the picture tonemapped as `render` shows it (.png)");
  reference_cmd->add_option("--resume", reference.resume,
                            "a reference .exr of the same scene to add the samples to");
  reference_cmd->add_option("--noise", reference.noise,
                            "folder of noise volumes saved by bake-noise");
  reference_cmd
      ->add_option("--white-furnace", reference.furnace,
                   "test mode: no sun, sky or air, albedo 1, a uniform environment of this "
                   "radiance (every path must return it)")
      ->check(CLI::Range(1e-3f, 1e3f));
  reference_cmd->add_flag("--no-sky-light", reference.no_sky_light,
                          "only the sun lights the clouds (the sky still shows behind them)");
  add_set_option(*reference_cmd, reference.sets, "after the scene file");
  add_gpu_options(*reference_cmd, reference.gpu);

  GpuOptions devices;
  CLI::App* devices_cmd =
      app.add_subcommand("devices", "list Vulkan devices and the one Nimbus picks");
  add_gpu_options(*devices_cmd, devices);

  CLI::App* keys_cmd =
      app.add_subcommand("scene-keys", "print every scene key as a Markdown table");
  refuse_empty_values(app);

  // CLI11 would only say "a subcommand is required" for a mistyped one; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string name = argv[1];
    bool known = false;
    std::string commands;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == name;
      commands += (commands.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "nimbus: unknown command '%s'; commands: %s\n", name.c_str(),
                   commands.c_str());
      return k_exit_bad_input;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "nimbus: %s (see nimbus --help)\n", e.what());
    return k_exit_bad_input;
  }

  if (std::string error = fault::configure_from_environment(); !error.empty()) {
    std::fprintf(stderr, "nimbus: %s\n", error.c_str());
    return k_exit_bad_input;
  }
  install_signal_cleanup();  // SIGINT, SIGTERM: remove temporaries, exit 130 / 143
  try {
    gpu_wait_policy();  // NIMBUS_GPU_TIMEOUT_S, read (and refused) before any GPU work
    if (render_cmd->parsed()) return run_render(render);
    if (bake_cmd->parsed()) return run_bake_noise(bake);
    if (demo_cmd->parsed()) return run_demo(demo);
    if (profile_cmd->parsed()) return run_profile(profile);
    if (bench_cmd->parsed()) return run_bench(bench);
    if (compare_cmd->parsed()) return run_compare(compare);
    if (reference_cmd->parsed()) return run_reference(reference);
    if (devices_cmd->parsed()) return run_devices(devices);
    if (keys_cmd->parsed()) {
      std::printf("%s", scene_keys_markdown().c_str());
      return k_exit_ok;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    return k_exit_bad_input;
  } catch (const EnvSwitchError& e) {  // NIMBUS_VALIDATION=maybe, NIMBUS_GPU_TIMEOUT_S=soon
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    return k_exit_bad_input;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    return k_exit_failure;
  }
  return k_exit_failure;
}
