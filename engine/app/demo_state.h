// What the demo's user controls, shared by its input handler (demo_input.cpp), its panels
// (demo_panels.cpp) and its frame loop (demo_command.cpp).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "io/scene.h"
#include "shared/gpu_params.h"
#include "timing/pass_timer.h"
#include "ui/weather_canvas.h"

namespace nimbus {

struct Screenshot {
  std::string path;
  bool pending = false;
};

// Orbit mode: the camera circles `pivot` (km east, km north) at `distance_m`, facing it.
struct Orbit {
  bool on = false;
  float pivot_east_km = 0, pivot_north_km = 0;
  float distance_m = 3000;  // 200 to 50000
  float rate_dps = 10;      // -90 to 90
};

// The sun from a time of day (ui/solar_position.h).
struct TimeOfDay {
  bool drive_sun = false;  // the sliders set sun.elevation_deg and azimuth_deg
  float hours = 14;        // 0 to 24, local solar time
  int day = 172;           // 1 to 365
  float latitude_deg = 45;
  bool playing = false;    // advance `hours` at `rate_hps`
  float rate_hps = 0.25f;  // hours per second, 0.01 to 4
};

// The weather-map painter (M): the canvas starts from a readback of the frame's weather map,
// and once painted the frame uses `painted` instead of the scene's map.
struct Painter {
  bool open = false;
  bool want_map = false;  // read the frame's weather map back into the canvas
  WeatherCanvas canvas;
  Brush brush;
  int show = 3;                               // 0-2 one channel as grey, 3 all three as colour
  std::shared_ptr<const Rgba8Image> painted;  // what the frame uses; null: the scene's map
  uint64_t painted_generation = 0;            // the canvas generation `painted` holds
  char path[512] = "weather-painted.png";
  bool print_rect = false;  // test hook: print the painter's rectangles once drawn

  // Forgets the canvas and the painted map (another scene was loaded).
  void discard() {
    canvas = {};
    painted.reset();
    painted_generation = 0;
    want_map = open;
  }
};

struct DemoState {
  std::shared_ptr<Scene> live;
  Scene defaults;          // what Reset returns to: the scene the demo was started with
  std::string scene_name;  // shown in the title: the preset, file or "custom"
  int view = 0;
  bool paused = false;        // time and wind (P)
  bool show_panel = true;     // F1
  bool show_help = false;     // H
  float fly_speed_mps = 200;  // 1 to 20000
  Orbit orbit;
  TimeOfDay time_of_day;
  int preset = -1;  // index into embedded_scene_names(), -1: none chosen
  char save_path[512] = "my-scene.json";
  Screenshot shot;
  std::deque<FrameTiming> timings;  // the last k_timing_history frames, oldest first
  gpu::CloudCounters counters{};    // the last frame's cloud work
  bool print_panel = false;         // test hook: print the panel's rectangle once drawn
  Painter painter;
  static constexpr size_t k_timing_history = 120;
};

// Loads a shipped scene (the preset combo, `preset NAME` of an input script) or a scene file
// (a dropped .json); a dropped .png or .exr becomes the weather image. Prints a one-line error
// and keeps the scene when it cannot.
void load_preset(DemoState& state, const std::string& name);
void load_dropped_file(DemoState& state, const std::string& path);

// The panel's Save as: the keys that differ from the defaults (ui/scene_changes.h) to `path`.
// Prints a one-line error when it cannot.
void save_scene_as(const DemoState& state, const std::string& path);

// Saves the painter's canvas as PNG at `path` (atomically) and makes it the scene's
// weather.image, so a saved scene refers to it. Prints a one-line error when it cannot.
void save_painted_weather(DemoState& state, const std::string& path);

}  // namespace nimbus
