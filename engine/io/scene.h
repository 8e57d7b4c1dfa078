// Scenes: JSON files of named parameters. Every parameter has a documented unit, range and
// default in one table (scene.cpp); `nimbus scene-keys` prints it as Markdown for docs/scenes.md.
// A scene can be three lines, and a typo, a wrong type or an out-of-range value is an error that
// names the file, the key and the range.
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

// Units, ranges and defaults live in the key table; scene_defaults() fills them in.
struct Scene {
  std::string description;
  std::filesystem::path folder;  // where the scene file is: relative paths resolve from here
  struct Camera {
    float east_km, north_km, altitude_m, fov_deg, yaw_deg, pitch_deg;
  } camera{};
  // A camera path: constant rates from the camera above, one frame every frame_s seconds (which
  // also advances the scene time, so the wind moves the clouds).
  struct Path {
    float yaw_dps, pitch_dps, forward_mps, frame_s;
  } path{};
  struct Sun {
    float elevation_deg, azimuth_deg, intensity;
  } sun{};
  float time_s = 0;
  struct Wind {
    float speed_mps, direction_deg, skew_m, updraft_mps;
  } wind{};
  struct Clouds {
    float bottom_km, top_km, coverage, density, extinction_per_km, erosion;
  } clouds{};
  struct Noise {
    float base_period_km, detail_period_km, curl_period_km, curl_strength_m;
  } noise{};
  struct Weather {
    float period_km, cells, seed, coverage_bias, precipitation_bias, type_bias;
    std::string image;  // PNG or EXR weather map instead of the generated one
  } weather{};
  struct Light {
    float eccentricity, silver_intensity, silver_spread, powder, ambient, precipitation_absorption,
        cone_length_m, multiple_scattering;
  } light{};
  struct March {
    float min_steps, max_steps, max_distance_km, haze_km;
    bool jitter;
  } march{};
  struct Cirrus {
    float coverage, altitude_km, period_km;
  } cirrus{};
  struct Sky {
    float ground_albedo;
  } sky{};
  struct Optimise {
    bool early_termination, adaptive_steps, empty_space_skipping, cheap_sampling, cheap_lighting;
  } optimise{};
  struct Temporal {
    bool enabled;
    float blend, clip_sigma;
  } temporal{};
  struct GodRays {
    bool enabled;
    float strength, decay, samples;
  } god_rays{};
  struct Tonemap {
    float exposure;
  } tonemap{};
};

enum class SceneKeyType { Number, Integer, Switch, Text };

struct SceneKey {
  std::string key;  // dotted path: "sun.elevation_deg"
  SceneKeyType type;
  std::string unit;
  double min, max;           // Number, Integer
  double default_number;     // Number, Integer
  bool default_switch;       // Switch
  std::string default_text;  // Text
  std::string description;
};

// Every key a scene may set, in documentation order.
const std::vector<SceneKey>& scene_keys();

// Every key at its documented default.
Scene scene_defaults();

// Parses scene JSON over the defaults; `origin` names the source in errors.
Scene parse_scene(const std::string& json_text, const std::string& origin);
Scene load_scene(const std::filesystem::path& path);
// The scene used when none is given (scenes/cumulus.json, embedded at build time).
Scene default_scene();
// An embedded shipped scene by name ("rain"); throws SceneError listing the names if unknown.
Scene embedded_scene(const std::string& name);
std::vector<std::string> embedded_scene_names();

// The scene as it stands at `frame` of its camera path (camera moved, time advanced).
Scene scene_at_frame(const Scene& scene, uint64_t frame);

// The scene as JSON with every key (for saving from the demo, and round-trip tests).
std::string scene_to_json(const Scene& scene);

// The field behind a key, for editors (the demo's panels); null if the key is of another type.
float* scene_number(Scene& scene, const std::string& key);
bool* scene_switch(Scene& scene, const std::string& key);
std::string* scene_text(Scene& scene, const std::string& key);

// Markdown table of scene_keys(), for docs.
std::string scene_keys_markdown();

}  // namespace nimbus
