#include "io/scene.h"

#include <nimbus_scenes.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

namespace nimbus {
namespace {

struct KeyBinding {
  SceneKey key;
  std::function<float&(Scene&)> field;
};

const std::vector<KeyBinding>& bindings() {
  static const std::vector<KeyBinding> table = {
      {{"camera.fov_deg", "degrees", 10, 120, 60, "vertical field of view"},
       [](Scene& s) -> float& { return s.camera.fov_deg; }},
      {{"camera.yaw_deg", "degrees", -360, 360, 0, "view direction: 0 north (-z), 90 east (+x)"},
       [](Scene& s) -> float& { return s.camera.yaw_deg; }},
      {{"camera.pitch_deg", "degrees", -89, 89, 8, "view elevation above the horizon"},
       [](Scene& s) -> float& { return s.camera.pitch_deg; }},
      {{"sun.elevation_deg", "degrees", -10, 90, 25, "sun height above the horizon"},
       [](Scene& s) -> float& { return s.sun.elevation_deg; }},
      {{"sun.azimuth_deg", "degrees", -360, 360, 20, "sun direction, same convention as yaw"},
       [](Scene& s) -> float& { return s.sun.azimuth_deg; }},
      {{"tonemap.exposure", "x", 0.01f, 100, 1, "linear exposure before the filmic curve"},
       [](Scene& s) -> float& { return s.tonemap.exposure; }},
  };
  return table;
}

std::string number(float v) {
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
    if (!value.is_number())
      throw SceneError(origin + ": key '" + key + "' must be a number, not " +
                       std::string(value.type_name()));
    double v = value.get<double>();
    const SceneKey& k = binding->key;
    if (!(v >= k.min && v <= k.max))
      throw SceneError(origin + ": key '" + key + "' = " + value.dump() + " is outside [" +
                       number(k.min) + ", " + number(k.max) + "] (" + k.unit + ")");
    binding->field(scene) = static_cast<float>(v);
  }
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
  for (const KeyBinding& b : bindings()) b.field(scene) = b.key.default_value;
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
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError("scene '" + path.string() + "' is a folder");
  if (!in) throw SceneError("cannot open scene file '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path.string());
}

Scene default_scene() {
  return parse_scene(std::string(nimbus::scenes::text("default")), "embedded default scene");
}

std::string scene_keys_markdown() {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const SceneKey& k : scene_keys())
    out += "| `" + k.key + "` | " + k.unit + " | " + number(k.min) + " – " + number(k.max) + " | " +
           number(k.default_value) + " | " + k.description + " |\n";
  return out;
}

}  // namespace nimbus
