// The subcommands of the `nimbus` executable. Exit codes: 0 success, 1 runtime failure (GPU,
// driver, disk), 2 bad input (flags, scene, output path, a size the device cannot render), 3 the
// validation layer reported messages (the output is still written), 130 / 143 interrupted by
// SIGINT / SIGTERM (temporaries removed; see io/atomic_file.h).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/scene.h"

namespace nimbus {
class Context;
class Renderer;
struct RenderRequest;
}  // namespace nimbus

namespace nimbus {

constexpr int k_exit_ok = 0;
constexpr int k_exit_failure = 1;
constexpr int k_exit_bad_input = 2;
constexpr int k_exit_validation = 3;

// Thrown for bad user input after flag parsing (scene, paths); main prints it and exits 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GpuOptions {
  bool validation = false;
  std::string device;
};

struct RenderOptions {
  GpuOptions gpu;
  std::string scene;  // a JSON file or a shipped scene's name; empty: the default (cumulus)
  std::string noise;  // folder of saved noise volumes; empty: bake
  std::string debug_view = "none";
  uint32_t width = 1280;
  uint32_t height = 720;
  uint32_t frames = 8;
  std::string out = "nimbus.png";
  bool no_aliasing = false;
  bool print_plan = false;
  std::vector<std::string> sets;  // --set KEY=VALUE over the scene, in command-line order
};

struct BakeNoiseOptions {
  GpuOptions gpu;
  std::string out;
};

struct ProfileOptions {
  GpuOptions gpu;
  std::string scene;
  uint32_t width = 640;
  uint32_t height = 360;
  uint32_t frames = 20;
  uint32_t warmup = 4;
  std::string csv;
  std::string trace;
  std::vector<std::string> sets;  // --set KEY=VALUE over the scene, in command-line order
};

struct BenchOptions {
  GpuOptions gpu;
  uint32_t width = 320;
  uint32_t height = 180;
  uint32_t frames = 5;
  uint32_t warmup = 1;
  uint32_t rounds = 2;
  std::string resolutions = "320x180,640x360,1280x720";
  std::string out_dir = "bench";
  std::vector<std::string> sets;  // --set KEY=VALUE over every benchmark view
};

// nimbus compare A B: GPU-free.
struct CompareOptions {
  std::string a, b;              // A is the reference
  std::string space = "linear";  // linear | display (image_metrics.h)
  double peak = 0;               // PSNR peak; 0: the largest value of A (linear), 1 (display)
  float exposure = 1;            // an EXR's exposure before the display curve
  std::string diff;              // heat map of the error (.png), when given
  double min_psnr = -1;          // exit 1 below this (dB), when >= 0
};

// nimbus reference: the path-traced reference (renderer/reference.h).
constexpr uint32_t k_max_reference_spp = 1u << 20;
struct ReferenceOptions {
  GpuOptions gpu;
  std::string scene;
  std::string noise;
  uint32_t width = 160;
  uint32_t height = 90;
  uint32_t spp = 64;          // samples a pixel this run adds
  uint32_t max_bounces = 64;  // scattering events a path may have (1: single scattering)
  std::string out = "reference.exr";
  std::string resume;         // a reference EXR to add the samples to
  std::string png;            // also write the tonemapped picture here, when given
  float furnace = 0;          // > 0: white-furnace test mode, uniform environment of this radiance
  bool no_sky_light = false;  // only the sun lights scattered paths
  std::vector<std::string> sets;
};

struct DemoOptions {
  GpuOptions gpu;
  std::string scene;
  uint32_t width = 1280;
  uint32_t height = 720;
  std::string present = "fifo";
  uint32_t frames = 0;  // 0: until the window closes
  std::string screenshot;
  bool no_ui = false;
  std::string resize_at;  // "FRAME:WxH": resize the window at that frame (tests)
  int minimize_at = -1;   // minimise the window at that frame, restore 3 frames later (tests)
  int64_t soak = -1;      // >= 0: the seed of a scripted soak run (app/soak_script.h; tests)
  std::string input;      // an input script (ui/input_script.h; tests)
  std::vector<std::string> sets;  // --set KEY=VALUE over the scene, in command-line order
};

int run_render(const RenderOptions& options);
int run_demo(const DemoOptions& options);
int run_profile(const ProfileOptions& options);
int run_bench(const BenchOptions& options);
int run_compare(const CompareOptions& options);
int run_reference(const ReferenceOptions& options);

// A scene file, or the name of a shipped scene (empty: the default), then `--set` overrides;
// the files the scene names are checked too (check_scene_files).
Scene resolve_scene(const std::string& name, const std::vector<std::string>& overrides = {});
// Throws InputError when a file the scene names (its weather image, its weather states' images)
// is missing or unreadable, or the states' images differ in size.
void check_scene_files(const Scene& scene);
// Renderer::check_limits, its refusal an InputError starting with `what` (the flags that asked
// for the size, "--width 16384 --height 16384").
void check_frame_limits(Renderer& renderer, const RenderRequest& request, const std::string& what,
                        uint64_t extra_host_bytes = 0);
std::string size_flags(uint32_t width, uint32_t height);
// Throws InputError unless `path` can be written: its folder exists and takes new files, and it
// is not itself a folder (profile's --csv and --trace).
void check_output_file(const std::string& path);
// 0, or 3 (with a message) when the validation layer reported anything.
int exit_status(const Context& context);
int run_bake_noise(const BakeNoiseOptions& options);

int run_devices(const GpuOptions& options);

}  // namespace nimbus
