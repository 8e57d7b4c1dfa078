// nimbus: the command-line front end. Parses flags with CLI11 and dispatches to a subcommand;
// turns every error into one line on stderr and an exit code (see app/commands.h).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/commands.h"
#include "io/image_writer.h"
#include "io/scene.h"
#include "vk/check.h"

namespace {

void add_gpu_options(CLI::App& command, nimbus::GpuOptions& gpu) {
  command.add_flag("--validation", gpu.validation,
                   "Khronos validation + synchronization validation (also NIMBUS_VALIDATION=1); "
                   "exit code 3 if it reports anything");
  command.add_option("--device", gpu.device,
                     "use the Vulkan device whose name contains this text (also NIMBUS_DEVICE)");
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
  render_cmd->add_option("--width", render.width, "image width in pixels")
      ->check(CLI::Range(1u, 16384u))
      ->capture_default_str();
  render_cmd->add_option("--height", render.height, "image height in pixels")
      ->check(CLI::Range(1u, 16384u))
      ->capture_default_str();
  render_cmd->add_option("--frames", render.frames, "frames to render; the last one is saved")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  render_cmd
      ->add_option("--out", render.out, ".png (tonemapped 8-bit sRGB) or .exr (linear half RGBA)")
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
  add_gpu_options(*render_cmd, render.gpu);

  BakeNoiseOptions bake;
  CLI::App* bake_cmd = app.add_subcommand("bake-noise", "bake the noise volumes and save them");
  bake_cmd->add_option("--out", bake.out, "folder to write base.nvol, detail.nvol, noise2d.nvol")
      ->required();
  add_gpu_options(*bake_cmd, bake.gpu);

  GpuOptions devices;
  CLI::App* devices_cmd =
      app.add_subcommand("devices", "list Vulkan devices and the one Nimbus picks");
  add_gpu_options(*devices_cmd, devices);

  CLI::App* keys_cmd =
      app.add_subcommand("scene-keys", "print every scene key as a Markdown table");

  // CLI11 would only say "a subcommand is required" for a mistyped one; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string name = argv[1];
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == name;
    if (!known) {
      std::fprintf(
          stderr,
          "nimbus: unknown command '%s'; commands: render, bake-noise, devices, scene-keys\n",
          name.c_str());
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

  try {
    if (render_cmd->parsed()) return run_render(render);
    if (bake_cmd->parsed()) return run_bake_noise(bake);
    if (devices_cmd->parsed()) return run_devices(devices);
    if (keys_cmd->parsed()) {
      std::printf("%s", scene_keys_markdown().c_str());
      return k_exit_ok;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    return k_exit_bad_input;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
    return k_exit_failure;
  }
  return k_exit_failure;
}
