// Scenes: JSON files of named parameters. Every parameter has a documented unit, range and
// default (the table in scene.cpp is the only place they are listed; `nimbus scene-keys` prints
// it as Markdown for docs/scenes.md), so a scene can be three lines and a typo is an error.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace nimbus {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Units, ranges and defaults are in the key table (scene.cpp); scene_defaults() fills them in.
struct Scene {
  std::string description;
  struct Camera {
    float fov_deg = 0;
    float yaw_deg = 0;
    float pitch_deg = 0;
  } camera;
  struct Sun {
    float elevation_deg = 0;
    float azimuth_deg = 0;
  } sun;
  struct Tonemap {
    float exposure = 0;
  } tonemap;
};

struct SceneKey {
  std::string key;  // dotted path: "sun.elevation_deg"
  std::string unit;
  float min, max, default_value;
  std::string description;
};

// Every key a scene may set, in documentation order.
const std::vector<SceneKey>& scene_keys();

// Every key at its documented default.
Scene scene_defaults();

// Parses scene JSON over the defaults; `origin` names the source in errors ("scenes/rain.json").
Scene parse_scene(const std::string& json_text, const std::string& origin);
Scene load_scene(const std::filesystem::path& path);
// The scene used when none is given (scenes/default.json, embedded at build time).
Scene default_scene();

// Markdown table of scene_keys(), for docs.
std::string scene_keys_markdown();

}  // namespace nimbus
