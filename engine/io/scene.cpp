#include "io/scene.h"

#include <nimbus_scenes.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>

namespace nimbus {
namespace {

using NumberField = std::function<float&(Scene&)>;
using SwitchField = std::function<bool&(Scene&)>;
using TextField = std::function<std::string&(Scene&)>;

struct KeyBinding {
  SceneKey key;
  std::variant<NumberField, SwitchField, TextField> field;
};

KeyBinding number(std::string key, std::string unit, double min, double max, double def,
                  std::string description, NumberField field, bool integer = false) {
  return {{std::move(key), integer ? SceneKeyType::Integer : SceneKeyType::Number, std::move(unit),
           min, max, def, false, "", std::move(description)},
          std::move(field)};
}

KeyBinding toggle(std::string key, bool def, std::string description, SwitchField field) {
  return {
      {std::move(key), SceneKeyType::Switch, "on/off", 0, 1, 0, def, "", std::move(description)},
      std::move(field)};
}

KeyBinding text(std::string key, std::string description, TextField field) {
  return {{std::move(key), SceneKeyType::Text, "path", 0, 0, 0, false, "", std::move(description)},
          std::move(field)};
}

#define FIELD(member)      \
  [](Scene & s) -> auto& { \
    return s.member;       \
  }

// The one table of scene parameters. Ranges are what the renderer handles sensibly; defaults
// give a fair-weather cumulus afternoon.
const std::vector<KeyBinding>& bindings() {
  static const std::vector<KeyBinding> table = {
      number("camera.east_km", "km", -1000, 1000, 0, "camera position east of the origin",
             FIELD(camera.east_km)),
      number("camera.north_km", "km", -1000, 1000, 0, "camera position north of the origin",
             FIELD(camera.north_km)),
      number("camera.altitude_m", "m", 0, 12000, 50, "camera height above the ground",
             FIELD(camera.altitude_m)),
      number("camera.fov_deg", "degrees", 10, 120, 60, "vertical field of view",
             FIELD(camera.fov_deg)),
      number("camera.yaw_deg", "degrees", -360, 360, 0,
             "view direction: 0 north (-z), 90 east (+x)", FIELD(camera.yaw_deg)),
      number("camera.pitch_deg", "degrees", -89, 89, 8, "view elevation above the horizon",
             FIELD(camera.pitch_deg)),
      number("path.yaw_dps", "degrees/s", -360, 360, 0,
             "camera path: turn rate (positive: to the east)", FIELD(path.yaw_dps)),
      number("path.pitch_dps", "degrees/s", -90, 90, 0, "camera path: pitch rate",
             FIELD(path.pitch_dps)),
      number("path.forward_mps", "m/s", -5000, 5000, 0,
             "camera path: horizontal speed along the initial heading", FIELD(path.forward_mps)),
      number("path.frame_s", "s", 0.001, 60, 0.0333333,
             "time between frames (advances the path and the wind)", FIELD(path.frame_s)),
      number("sun.elevation_deg", "degrees", -10, 90, 25, "sun height above the horizon",
             FIELD(sun.elevation_deg)),
      number("sun.azimuth_deg", "degrees", -360, 360, 30, "sun direction, same convention as yaw",
             FIELD(sun.azimuth_deg)),
      number("sun.intensity", "", 0, 200, 20, "sun irradiance above the atmosphere (scene units)",
             FIELD(sun.intensity)),
      number("time_s", "s", 0, 1e6, 0, "scene time: moves the clouds with the wind", FIELD(time_s)),
      number("wind.speed_mps", "m/s", 0, 100, 10, "cloud drift speed", FIELD(wind.speed_mps)),
      number("wind.direction_deg", "degrees", -360, 360, 90,
             "direction the wind blows toward, same convention as yaw", FIELD(wind.direction_deg)),
      number("wind.skew_m", "m", 0, 5000, 600, "how far cloud tops lean downwind of their bases",
             FIELD(wind.skew_m)),
      number("wind.updraft_mps", "m/s", 0, 10, 0.5, "slow upward drift of the noise",
             FIELD(wind.updraft_mps)),
      number("clouds.bottom_km", "km", 0.1, 10, 1.5, "cloud layer bottom above the ground",
             FIELD(clouds.bottom_km)),
      number("clouds.top_km", "km", 0.5, 15, 4.5,
             "cloud layer top (at least 0.2 km above the bottom)", FIELD(clouds.top_km)),
      number("clouds.coverage", "x", 0, 2, 1, "scales the weather map's coverage",
             FIELD(clouds.coverage)),
      number("clouds.density", "x", 0, 10, 1, "scales the density everywhere",
             FIELD(clouds.density)),
      number("clouds.extinction_per_km", "1/km", 1, 500, 40,
             "extinction at density 1 (how quickly light is lost)",
             FIELD(clouds.extinction_per_km)),
      number("clouds.erosion", "", 0, 1, 0.6, "how much detail noise eats into the edges",
             FIELD(clouds.erosion)),
      number("noise.base_period_km", "km", 1, 200, 14, "tile size of the base-shape volume",
             FIELD(noise.base_period_km)),
      number("noise.detail_period_km", "km", 0.1, 20, 1.0, "tile size of the detail volume",
             FIELD(noise.detail_period_km)),
      number("noise.curl_period_km", "km", 0.5, 50, 5, "tile size of the curl noise",
             FIELD(noise.curl_period_km)),
      number("noise.curl_strength_m", "m", 0, 2000, 250, "how far curl noise pushes detail samples",
             FIELD(noise.curl_strength_m)),
      number("weather.period_km", "km", 5, 1000, 60, "tile size of the weather map",
             FIELD(weather.period_km)),
      number("weather.cells", "", 1, 32, 5, "noise cells across the generated weather map",
             FIELD(weather.cells), true),
      number("weather.seed", "", 0, 1000000, 1, "seed of the generated weather map",
             FIELD(weather.seed), true),
      number("weather.coverage_bias", "", -1, 1, 0, "added to the generated coverage",
             FIELD(weather.coverage_bias)),
      number("weather.precipitation_bias", "", -1, 1, 0, "added to the generated precipitation",
             FIELD(weather.precipitation_bias)),
      number("weather.type_bias", "", -1, 1, 0.3,
             "added to the generated type (0 stratus, 0.5 stratocumulus, 1 cumulus)",
             FIELD(weather.type_bias)),
      text("weather.image",
           "PNG or EXR weather map (R coverage, G precipitation, B type) instead of the "
           "generated one; relative to the scene file",
           FIELD(weather.image)),
      number("light.eccentricity", "", 0, 0.99, 0.6, "Henyey-Greenstein g of the main lobe",
             FIELD(light.eccentricity)),
      number("light.silver_intensity", "", 0, 2, 0.7, "strength of the silver-lining lobe",
             FIELD(light.silver_intensity)),
      number("light.silver_spread", "", 0, 0.99, 0.1, "width of the silver-lining lobe",
             FIELD(light.silver_spread)),
      number("light.powder", "", 0, 1, 0.6, "strength of the powdered-sugar darkening",
             FIELD(light.powder)),
      number("light.ambient", "x", 0, 4, 1, "sky light on the clouds", FIELD(light.ambient)),
      number("light.precipitation_absorption", "x", 0, 10, 3,
             "extra absorption per unit precipitation (darker rain clouds)",
             FIELD(light.precipitation_absorption)),
      number("light.multiple_scattering", "x", 0, 8, 2,
             "isotropic multiply-scattered light (brightens clouds lit from behind the viewer)",
             FIELD(light.multiple_scattering)),
      number("light.cone_length_m", "m", 50, 5000, 600, "length of the light cone toward the sun",
             FIELD(light.cone_length_m)),
      number("march.min_steps", "", 4, 512, 48, "steps of the shortest (zenith) rays",
             FIELD(march.min_steps), true),
      number("march.max_steps", "", 8, 1024, 128, "steps of the longest (horizon) rays",
             FIELD(march.max_steps), true),
      number("march.max_distance_km", "km", 5, 400, 60, "rays stop marching after this distance",
             FIELD(march.max_distance_km)),
      number("march.haze_km", "km", 1, 1000, 45, "distance at which clouds fade 63% into the sky",
             FIELD(march.haze_km)),
      toggle("march.jitter", true, "Halton-jitter the ray start per frame", FIELD(march.jitter)),
      number("cirrus.coverage", "", 0, 1, 0, "coverage of the high cirrus layer",
             FIELD(cirrus.coverage)),
      number("cirrus.altitude_km", "km", 5, 15, 9, "height of the cirrus layer",
             FIELD(cirrus.altitude_km)),
      number("cirrus.period_km", "km", 2, 200, 25, "tile size of the cirrus texture",
             FIELD(cirrus.period_km)),
      number("sky.ground_albedo", "", 0, 1, 0.035,
             "brightness of the ground/ocean below the horizon", FIELD(sky.ground_albedo)),
      toggle("optimise.early_termination", true, "stop a ray once transmittance < 0.01",
             FIELD(optimise.early_termination)),
      toggle("optimise.adaptive_steps", true, "step count by ray length (min to max steps)",
             FIELD(optimise.adaptive_steps)),
      toggle("optimise.empty_space_skipping", true,
             "double the step in empty space, step back on a hit",
             FIELD(optimise.empty_space_skipping)),
      toggle("optimise.cheap_sampling", true, "skip the detail noise where the base is empty",
             FIELD(optimise.cheap_sampling)),
      toggle("optimise.cheap_lighting", true, "march toward the sun only inside cloud",
             FIELD(optimise.cheap_lighting)),
      toggle("temporal.enabled", true,
             "trace a quarter of the pixels per frame and reproject the rest",
             FIELD(temporal.enabled)),
      number("temporal.blend", "", 0.02, 1, 0.1,
             "smallest weight of a new sample in a pixel's running mean", FIELD(temporal.blend)),
      number("temporal.clip_sigma", "sigmas", 0.5, 8, 2.5,
             "history is clipped to the mean +- this many deviations of the new samples nearby",
             FIELD(temporal.clip_sigma)),
      toggle("god_rays.enabled", true, "crepuscular rays from the sun through cloud gaps",
             FIELD(god_rays.enabled)),
      number("god_rays.strength", "x", 0, 4, 0.5, "brightness of the rays",
             FIELD(god_rays.strength)),
      number("god_rays.decay", "", 0.8, 1, 0.97, "fall-off per sample along a ray",
             FIELD(god_rays.decay)),
      number("god_rays.samples", "", 4, 128, 48, "samples per pixel toward the sun",
             FIELD(god_rays.samples), true),
      number("tonemap.exposure", "x", 0.01, 100, 1, "linear exposure before the filmic curve",
             FIELD(tonemap.exposure)),
  };
  return table;
}

#undef FIELD

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void apply(const nlohmann::json& object, const std::string& prefix, const std::string& origin,
           Scene& scene) {
  for (const auto& [name, value] : object.items()) {
    std::string key = prefix.empty() ? name : prefix + "." + name;
    if (key == "description") {
      if (!value.is_string()) throw SceneError(origin + ": key 'description' must be a string");
      scene.description = value.get<std::string>();
      continue;
    }
    const KeyBinding* binding = nullptr;
    bool is_group = false;
    for (const KeyBinding& b : bindings()) {
      if (b.key.key == key) binding = &b;
      if (b.key.key.rfind(key + ".", 0) == 0) is_group = true;
    }
    if (is_group) {
      if (!value.is_object()) throw SceneError(origin + ": key '" + key + "' must be an object");
      apply(value, key, origin, scene);
      continue;
    }
    if (!binding) throw SceneError(origin + ": unknown key '" + key + "'");
    const SceneKey& k = binding->key;
    auto type_error = [&](const char* wanted) {
      return SceneError(origin + ": key '" + key + "' must be " + wanted + ", not " +
                        std::string(value.type_name()));
    };
    switch (k.type) {
      case SceneKeyType::Number:
      case SceneKeyType::Integer: {
        if (!value.is_number()) throw type_error("a number");
        double v = value.get<double>();
        if (!(v >= k.min && v <= k.max))
          throw SceneError(origin + ": key '" + key + "' = " + value.dump() + " is outside [" +
                           format_number(k.min) + ", " + format_number(k.max) + "]" +
                           (k.unit.empty() ? "" : " (" + k.unit + ")"));
        if (k.type == SceneKeyType::Integer && std::floor(v) != v)
          throw SceneError(origin + ": key '" + key + "' must be a whole number, not " +
                           value.dump());
        std::get<NumberField>(binding->field)(scene) = static_cast<float>(v);
        break;
      }
      case SceneKeyType::Switch:
        if (!value.is_boolean()) throw type_error("true or false");
        std::get<SwitchField>(binding->field)(scene) = value.get<bool>();
        break;
      case SceneKeyType::Text:
        if (!value.is_string()) throw type_error("a string");
        std::get<TextField>(binding->field)(scene) = value.get<std::string>();
        break;
    }
  }
}

// Rules that involve two keys.
void check_consistency(const Scene& s, const std::string& origin) {
  if (s.clouds.top_km < s.clouds.bottom_km + 0.2f)
    throw SceneError(origin + ": clouds.top_km (" + format_number(s.clouds.top_km) +
                     ") must be at least 0.2 above clouds.bottom_km (" +
                     format_number(s.clouds.bottom_km) + ")");
  if (s.march.max_steps < s.march.min_steps)
    throw SceneError(origin + ": march.max_steps (" + format_number(s.march.max_steps) +
                     ") must not be below march.min_steps (" + format_number(s.march.min_steps) +
                     ")");
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = [] {
    std::vector<SceneKey> out;
    for (const KeyBinding& b : bindings()) out.push_back(b.key);
    return out;
  }();
  return keys;
}

Scene scene_defaults() {
  Scene scene;
  for (const KeyBinding& b : bindings()) {
    if (auto* f = std::get_if<NumberField>(&b.field))
      (*f)(scene) = static_cast<float>(b.key.default_number);
    if (auto* f = std::get_if<SwitchField>(&b.field)) (*f)(scene) = b.key.default_switch;
    if (auto* f = std::get_if<TextField>(&b.field)) (*f)(scene) = b.key.default_text;
  }
  return scene;
}

Scene parse_scene(const std::string& json_text, const std::string& origin) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    std::string what = e.what();
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    throw SceneError(origin + ": invalid JSON: " + what);
  }
  if (!doc.is_object()) throw SceneError(origin + ": a scene must be a JSON object");
  Scene scene = scene_defaults();
  apply(doc, "", origin, scene);
  check_consistency(scene, origin);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError("scene '" + path.string() + "' is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError("cannot open scene file '" + path.string() + "'");
  std::ostringstream content;
  content << in.rdbuf();
  Scene scene = parse_scene(content.str(), path.string());
  scene.folder = path.parent_path();
  return scene;
}

std::vector<std::string> embedded_scene_names() {
  std::vector<std::string> out;
  for (std::string_view n : nimbus::scenes::names()) out.emplace_back(n);
  return out;
}

Scene embedded_scene(const std::string& name) {
  std::string_view content = nimbus::scenes::text(name);
  if (content.empty()) {
    std::string list;
    for (const std::string& n : embedded_scene_names()) list += (list.empty() ? "" : ", ") + n;
    throw SceneError("no shipped scene '" + name + "'; shipped: " + list);
  }
  return parse_scene(std::string(content), "scenes/" + name + ".json");
}

Scene default_scene() {
  return embedded_scene("cumulus");
}

Scene scene_at_frame(const Scene& scene, uint64_t frame) {
  Scene s = scene;
  const double t = double(frame) * scene.path.frame_s;
  s.time_s = static_cast<float>(scene.time_s + t);
  s.camera.yaw_deg = static_cast<float>(scene.camera.yaw_deg + scene.path.yaw_dps * t);
  s.camera.pitch_deg = static_cast<float>(
      std::clamp(scene.camera.pitch_deg + scene.path.pitch_dps * t, -89.0, 89.0));
  const double heading = scene.camera.yaw_deg * 3.14159265358979 / 180.0;
  const double distance_km = scene.path.forward_mps * t / 1000.0;
  s.camera.east_km = static_cast<float>(scene.camera.east_km + std::sin(heading) * distance_km);
  s.camera.north_km = static_cast<float>(scene.camera.north_km + std::cos(heading) * distance_km);
  return s;
}

std::string scene_to_json(const Scene& scene) {
  nlohmann::ordered_json doc;
  if (!scene.description.empty()) doc["description"] = scene.description;
  Scene copy = scene;
  for (const KeyBinding& b : bindings()) {
    nlohmann::ordered_json* node = &doc;
    std::string key = b.key.key;
    size_t start = 0, dot;
    while ((dot = key.find('.', start)) != std::string::npos) {
      node = &(*node)[key.substr(start, dot - start)];
      start = dot + 1;
    }
    std::string leaf = key.substr(start);
    if (auto* f = std::get_if<NumberField>(&b.field)) {
      float v = (*f)(copy);
      if (b.key.type == SceneKeyType::Integer)
        (*node)[leaf] = static_cast<long long>(v);
      else
        (*node)[leaf] = v;
    }
    if (auto* f = std::get_if<SwitchField>(&b.field)) (*node)[leaf] = (*f)(copy);
    if (auto* f = std::get_if<TextField>(&b.field)) (*node)[leaf] = (*f)(copy);
  }
  return doc.dump(2) + "\n";
}

namespace {
template <typename Field, typename Value>
Value* field_of(Scene& scene, const std::string& key) {
  for (const KeyBinding& b : bindings())
    if (b.key.key == key)
      if (auto* f = std::get_if<Field>(&b.field)) return &(*f)(scene);
  return nullptr;
}
}  // namespace

float* scene_number(Scene& scene, const std::string& key) {
  return field_of<NumberField, float>(scene, key);
}
bool* scene_switch(Scene& scene, const std::string& key) {
  return field_of<SwitchField, bool>(scene, key);
}
std::string* scene_text(Scene& scene, const std::string& key) {
  return field_of<TextField, std::string>(scene, key);
}

std::string scene_keys_markdown() {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const SceneKey& k : scene_keys()) {
    std::string range, def;
    switch (k.type) {
      case SceneKeyType::Number:
      case SceneKeyType::Integer:
        range = format_number(k.min) + " – " + format_number(k.max) +
                (k.type == SceneKeyType::Integer ? ", whole" : "");
        def = format_number(k.default_number);
        break;
      case SceneKeyType::Switch:
        range = "true / false";
        def = k.default_switch ? "true" : "false";
        break;
      case SceneKeyType::Text:
        range = "text";
        def = k.default_text.empty() ? "(none)" : k.default_text;
        break;
    }
    out += "| `" + k.key + "` | " + k.unit + " | " + range + " | " + def + " | " + k.description +
           " |\n";
  }
  return out;
}

}  // namespace nimbus
