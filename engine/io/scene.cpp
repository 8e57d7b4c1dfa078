#include "io/scene.h"

#include <nimbus_scenes.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <variant>

#include "io/input_file.h"

namespace nimbus {
namespace {

using NumberField = std::function<float&(Scene&)>;
using SwitchField = std::function<bool&(Scene&)>;
using TextField = std::function<std::string&(Scene&)>;

struct KeyBinding {
  SceneKey key;
  std::variant<NumberField, SwitchField, TextField> field;
};

KeyBinding row_Number(const char* group, std::string key, const char* label, const char* unit,
                      double min, double max, double def, const char* meaning, NumberField field) {
  return {
      {std::move(key), group, label, SceneKeyType::Number, unit, min, max, def, false, "", meaning},
      std::move(field)};
}

KeyBinding row_Integer(const char* group, std::string key, const char* label, const char* unit,
                       double min, double max, double def, const char* meaning, NumberField field) {
  KeyBinding b = row_Number(group, std::move(key), label, unit, min, max, def, meaning, field);
  b.key.type = SceneKeyType::Integer;
  return b;
}

KeyBinding row_Switch(const char* group, std::string key, const char* label, const char* unit,
                      double min, double max, bool def, const char* meaning, SwitchField field) {
  return {{std::move(key), group, label, SceneKeyType::Switch, unit, min, max, 0, def, "", meaning},
          std::move(field)};
}

KeyBinding row_Text(const char* group, std::string key, const char* label, const char* unit,
                    double min, double max, const char* def, const char* meaning, TextField field) {
  return {
      {std::move(key), group, label, SceneKeyType::Text, unit, min, max, 0, false, def, meaning},
      std::move(field)};
}

// A Choice row: a Text key whose value must be one of the names its unit lists ("a|b").
KeyBinding row_Choice(const char* group, std::string key, const char* label, const char* unit,
                      double min, double max, const char* def, const char* meaning,
                      TextField field) {
  KeyBinding b = row_Text(group, std::move(key), label, "", min, max, def, meaning, field);
  std::string names = unit;
  for (size_t start = 0;;) {
    const size_t bar = names.find('|', start);
    b.key.choices.push_back(names.substr(start, bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return b;
}

// One binding per row of scene_table.h: the key, its documentation and the field it sets.
#define NIMBUS_BIND(group, member, Type, label, unit, min, max, def, meaning) \
  row_##Type(                                                                 \
      #group, #group "." #member, label, unit, min, max, def, meaning,        \
      [](Scene & s) -> auto& { return s.group.member; }),
#define NIMBUS_BIND_TOP(group, member, Type, label, unit, min, max, def, meaning) \
  row_##Type(                                                                     \
      #group, #member, label, unit, min, max, def, meaning,                       \
      [](Scene & s) -> auto& { return s.member; }),
#define NIMBUS_BIND_GROUP(group, Struct, title) NIMBUS_SCENE_KEYS_##group(NIMBUS_BIND)
#define NIMBUS_BIND_TOP_GROUP(group, title) NIMBUS_SCENE_KEYS_##group(NIMBUS_BIND_TOP)

const std::vector<KeyBinding>& bindings() {
  static const std::vector<KeyBinding> table = {
      NIMBUS_SCENE_GROUPS(NIMBUS_BIND_GROUP, NIMBUS_BIND_TOP_GROUP)};
  return table;
}

#undef NIMBUS_BIND_TOP_GROUP
#undef NIMBUS_BIND_GROUP
#undef NIMBUS_BIND_TOP
#undef NIMBUS_BIND

const KeyBinding* find_binding(const std::string& key) {
  for (const KeyBinding& b : bindings())
    if (b.key.key == key) return &b;
  return nullptr;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A key as messages show it: control characters escaped (an error stays one line) and at most
// 80 characters (a key can be as long as the file).
std::string printable(std::string_view key) {
  constexpr size_t k_max_shown = 80;
  std::string out;
  for (unsigned char c : key.substr(0, k_max_shown)) {
    if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  if (key.size() > k_max_shown) out += "...";
  return out;
}

// Sets one key from a JSON value, with the key's type and range checks.
void set_key(const KeyBinding& binding, const nlohmann::json& value, const std::string& origin,
             Scene& scene) {
  const SceneKey& k = binding.key;
  const std::string& key = k.key;  // from the table: printable as it is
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
      std::get<NumberField>(binding.field)(scene) = static_cast<float>(v);
      break;
    }
    case SceneKeyType::Switch:
      if (!value.is_boolean()) throw type_error("true or false");
      std::get<SwitchField>(binding.field)(scene) = value.get<bool>();
      break;
    case SceneKeyType::Text:
      if (!value.is_string()) throw type_error("a string");
      if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(),
                                          value.get<std::string>()) == k.choices.end())
        throw SceneError(origin + ": key '" + key + "' = '" + printable(value.get<std::string>()) +
                         "' is not one of " + scene_key_range(k));
      std::get<TextField>(binding.field)(scene) = value.get<std::string>();
      break;
  }
}

// `seen`: the keys set so far, so that one key spelled two ways ({"sun": {"intensity": 1}} and
// {"sun.intensity": 2}) is a duplicate too.
void apply(const nlohmann::json& object, const std::string& prefix, const std::string& origin,
           Scene& scene, std::set<std::string>& seen) {
  for (const auto& [name, value] : object.items()) {
    std::string key = prefix.empty() ? name : prefix + "." + name;
    if (!seen.insert(key).second)
      throw SceneError(origin + ": duplicate key '" + printable(key) + "'");
    if (key == "description") {
      if (!value.is_string()) throw SceneError(origin + ": key 'description' must be a string");
      scene.description = value.get<std::string>();
      continue;
    }
    bool is_group = false;
    for (const KeyBinding& b : bindings())
      if (b.key.key.rfind(key + ".", 0) == 0) is_group = true;
    if (is_group) {
      if (!value.is_object()) throw SceneError(origin + ": key '" + key + "' must be an object");
      apply(value, key, origin, scene, seen);
      continue;
    }
    const KeyBinding* binding = find_binding(key);
    if (!binding) throw SceneError(origin + ": unknown key '" + printable(key) + "'");
    set_key(*binding, value, origin, scene);
  }
}

// Rules that involve two keys.
void check_consistency(const Scene& s, const std::string& origin) {
  if (s.clouds.top_km < s.clouds.bottom_km + 0.2f)
    throw SceneError(origin + ": clouds.top_km (" + format_number(s.clouds.top_km) +
                     ") must be at least 0.2 above clouds.bottom_km (" +
                     format_number(s.clouds.bottom_km) + ")");
  if (s.temporal.block != 2 && s.temporal.block != 4)
    throw SceneError(origin + ": temporal.block (" + format_number(s.temporal.block) +
                     ") must be 2 or 4");
  if (s.march.max_steps < s.march.min_steps)
    throw SceneError(origin + ": march.max_steps (" + format_number(s.march.max_steps) +
                     ") must not be below march.min_steps (" + format_number(s.march.min_steps) +
                     ")");
  // Times in order, and each transition ends before the next begins (the first state holds from
  // the start), so a frame blends at most two states.
  for (size_t i = 1; i < s.weather_states.size(); ++i) {
    const float gap = s.weather_states[i].at_s - s.weather_states[i - 1].at_s;
    if (!(gap > 0))
      throw SceneError(origin + ": weather_states[" + std::to_string(i) + "].at_s (" +
                       format_number(s.weather_states[i].at_s) + ") must be after weather_states[" +
                       std::to_string(i - 1) + "].at_s (" +
                       format_number(s.weather_states[i - 1].at_s) + ")");
    if (i >= 2 && !(gap >= s.weather.transition_s))
      throw SceneError(
          origin + ": weather_states[" + std::to_string(i) + "].at_s (" +
          format_number(s.weather_states[i].at_s) + ") must be at least weather.transition_s (" +
          format_number(s.weather.transition_s) + ") after weather_states[" +
          std::to_string(i - 1) + "].at_s (" + format_number(s.weather_states[i - 1].at_s) + ")");
  }
  // Octave i's light fades as exp(-a^i tau) and counts b^i: a deeper reach than its weight would
  // brighten the interior beyond what the light entering it carries (Wrenninge 2013).
  if (s.light.octave_extinction > s.light.octave_contribution)
    throw SceneError(origin + ": light.octave_extinction (" +
                     format_number(s.light.octave_extinction) +
                     ") must not exceed light.octave_contribution (" +
                     format_number(s.light.octave_contribution) + ")");
}

// nlohmann keeps the last of two equal keys in one object without a word; this parser callback
// refuses the second, naming it in full ("sun.elevation_deg"). It follows the open objects and
// arrays to know each key's path, and refuses nesting deeper than a scene could use (2 levels)
// by far, which keeps the work per byte bounded.
class DuplicateKeyCheck {
 public:
  static constexpr size_t k_max_depth = 32;

  explicit DuplicateKeyCheck(const std::string& origin) : origin_(origin) {}

  bool operator()(int, nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (levels_.size() >= k_max_depth)
          throw SceneError(origin_ + ": invalid JSON: nested deeper than " +
                           std::to_string(k_max_depth) + " levels (a scene needs 2)");
        levels_.push_back({leaf_name(), event == Event::array_start, {}});
        last_key_.clear();
        break;
      case Event::object_end:
      case Event::array_end:
        if (!levels_.empty()) levels_.pop_back();
        break;
      case Event::key:
        last_key_ = parsed.get<std::string>();
        if (!levels_.empty() && !levels_.back().keys.insert(last_key_).second)
          throw SceneError(origin_ + ": duplicate key '" + printable(key_path()) + "'");
        break;
      case Event::value:
        break;
    }
    return true;  // keep everything: the check only refuses
  }

 private:
  // The name of the value that comes next within the open object or array.
  std::string leaf_name() const {
    return !levels_.empty() && levels_.back().array ? "[]" : last_key_;
  }
  // "sun.elevation_deg": the open levels' names (the outermost has none), then the last key.
  std::string key_path() const {
    std::string path;
    for (size_t i = 1; i < levels_.size(); ++i) path += levels_[i].name + ".";
    return path + last_key_;
  }

  struct Level {
    std::string name;
    bool array;
    std::set<std::string> keys;
  };
  const std::string& origin_;
  std::vector<Level> levels_;
  std::string last_key_;
};

// The fields a weather state may give: the weather.* keys that shape one map (the map's tile
// size and the transition's length are the scene's, one for all states), and its time.
constexpr const char* k_state_fields[] = {
    "cells", "seed", "coverage_bias", "precipitation_bias", "type_bias", "image"};
// At most this many states: each is a map of its own on the GPU (1 MiB at 512 x 512).
constexpr size_t k_max_weather_states = 8;

std::string state_fields_list() {
  std::string out = "at_s";
  for (const char* f : k_state_fields) out += std::string(", ") + f;
  return out;
}

// "weather_states": [{"at_s": 0, "seed": 3}, {"at_s": 600, "image": "front.png"}]. Each state
// starts from `base` (the scene's weather.* keys, without its image) and checks every field as
// the weather.* key of that name, so ranges and messages are the table's.
std::vector<WeatherState> parse_weather_states(const nlohmann::json& list,
                                               const std::string& origin, const Scene& base) {
  if (!list.is_array())
    throw SceneError(origin + ": key 'weather_states' must be an array of objects, not " +
                     std::string(list.type_name()));
  if (list.empty() || list.size() > k_max_weather_states)
    throw SceneError(origin + ": weather_states lists " + std::to_string(list.size()) +
                     " states; it takes 1 to " + std::to_string(k_max_weather_states));
  std::vector<WeatherState> states;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = origin + ": weather_states[" + std::to_string(i) + "]";
    const nlohmann::json& item = list[i];
    if (!item.is_object())
      throw SceneError(where + " must be an object such as {\"at_s\": 0, \"seed\": 3}, not " +
                       std::string(item.type_name()));
    Scene scratch = base;
    scratch.weather.image.clear();
    WeatherState state;
    bool has_time = false, generated = false;
    for (const auto& [name, value] : item.items()) {
      if (name == "at_s") {
        if (!value.is_number() || !(value.get<double>() >= 0 && value.get<double>() <= 1e6))
          throw SceneError(where + ": 'at_s' must be a number of seconds in [0, 1e+06], not " +
                           printable(value.dump()));
        state.at_s = value.get<float>();
        has_time = true;
        continue;
      }
      const bool known = std::find(std::begin(k_state_fields), std::end(k_state_fields), name) !=
                         std::end(k_state_fields);
      if (!known)
        throw SceneError(where + ": unknown field '" + printable(name) + "' (a state takes " +
                         state_fields_list() + ")");
      generated = generated || name != "image";
      set_key(*find_binding("weather." + name), value, where, scratch);
    }
    if (!has_time) throw SceneError(where + ": 'at_s' (when the state begins) is missing");
    if (generated && !scratch.weather.image.empty())
      throw SceneError(where +
                       ": gives an image and generated fields; a state is one or the other");
    state.weather = scratch.weather;
    states.push_back(std::move(state));
  }
  return states;
}

// The shortest decimal that reads back as `v`, as a double: 0.99f is saved as 0.99, not as
// 0.9900000095367432, which lies above the key's range end of 0.99 and would not load again.
double shortest_decimal(float v) {
  char buf[32];
  for (int digits = 1; digits <= 9; ++digits) {  // 9 significant digits identify any float
    std::snprintf(buf, sizeof buf, "%.*g", digits, double(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return std::strtod(buf, nullptr);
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

const std::vector<SceneKeyGroup>& scene_key_groups() {
#define NIMBUS_GROUP_ROW(group, Struct, title) {#group, title},
#define NIMBUS_TOP_GROUP_ROW(group, title) {#group, title},
  static const std::vector<SceneKeyGroup> groups = {
      NIMBUS_SCENE_GROUPS(NIMBUS_GROUP_ROW, NIMBUS_TOP_GROUP_ROW)};
#undef NIMBUS_TOP_GROUP_ROW
#undef NIMBUS_GROUP_ROW
  return groups;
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

Scene parse_scene(std::string_view json_text, const std::string& origin) {
  // nlohmann's lexer takes a NUL byte for the end of the input, so "{...}\0anything" would pass.
  if (const size_t nul = json_text.find('\0'); nul != std::string_view::npos)
    throw SceneError(origin + ": invalid JSON: a NUL byte at offset " + std::to_string(nul));
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text.begin(), json_text.end(), DuplicateKeyCheck(origin));
  } catch (const nlohmann::json::exception& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ..." (or
    // out_of_range.406 "number overflow parsing '1e309'").
    std::string what = e.what();
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    throw SceneError(origin + ": invalid JSON: " + what);
  }
  if (!doc.is_object()) throw SceneError(origin + ": a scene must be a JSON object");
  Scene scene = scene_defaults();
  // The one key that is a list: read after the rest, as its states start from the weather.* keys.
  nlohmann::json states;
  const bool has_states = doc.contains("weather_states");
  if (has_states) {
    states = doc["weather_states"];
    doc.erase("weather_states");
  }
  std::set<std::string> seen;
  apply(doc, "", origin, scene, seen);
  if (has_states) scene.weather_states = parse_weather_states(states, origin, scene);
  check_consistency(scene, origin);
  return scene;
}

void apply_overrides(Scene& scene, const std::vector<std::string>& overrides) {
  const std::string origin = "--set";
  for (const std::string& item : overrides) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SceneError(origin + ": '" + item + "' is not KEY=VALUE (e.g. clouds.coverage=0.3)");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    const KeyBinding* binding = find_binding(key);
    if (!binding) throw SceneError(origin + ": unknown key '" + printable(key) + "'");
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;  // not JSON: plain text
    set_key(*binding, value, origin, scene);
    // A path typed on the command line is relative to where it was typed, not to the scene.
    if (binding->key.type == SceneKeyType::Text && binding->key.choices.empty()) {
      std::string& path = std::get<TextField>(binding->field)(scene);
      if (!path.empty() && std::filesystem::path(path).is_relative())
        path = std::filesystem::absolute(path).string();
    }
  }
  check_consistency(scene, origin);
}

Scene load_scene(const std::filesystem::path& path) {
  std::string content;
  try {
    content = InputFile(path, "scene file", k_max_scene_file_bytes).read_all();
  } catch (const IoError& e) {
    throw SceneError(e.what());
  }
  Scene scene = parse_scene(content, path.string());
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

// A key's value in `scene` as the scene file writes it (an integer without a fraction).
nlohmann::ordered_json key_value(const KeyBinding& b, Scene& scene) {
  if (auto* f = std::get_if<NumberField>(&b.field)) {
    const float v = (*f)(scene);
    if (b.key.type == SceneKeyType::Integer) return static_cast<long long>(v);
    return shortest_decimal(v);
  }
  if (auto* f = std::get_if<SwitchField>(&b.field)) return (*f)(scene);
  return (*std::get_if<TextField>(&b.field))(scene);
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
    (*node)[key.substr(start)] = key_value(b, copy);
  }
  // Each state's fields (k_state_fields), written through their weather.* keys' bindings: an
  // image state gives its image, a generated one every other field.
  for (const WeatherState& state : scene.weather_states) {
    nlohmann::ordered_json item;
    item["at_s"] = shortest_decimal(state.at_s);
    copy.weather = state.weather;
    const bool image = !state.weather.image.empty();
    for (const char* name : k_state_fields)
      if ((std::string(name) == "image") == image)
        item[name] = key_value(*find_binding(std::string("weather.") + name), copy);
    doc["weather_states"].push_back(item);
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

std::string scene_key_range(const SceneKey& k) {
  switch (k.type) {
    case SceneKeyType::Number:
    case SceneKeyType::Integer:
      return format_number(k.min) + " – " + format_number(k.max) +
             (k.type == SceneKeyType::Integer ? ", whole" : "");
    case SceneKeyType::Switch:
      return "true / false";
    case SceneKeyType::Text: {
      if (k.choices.empty()) return "text";
      std::string out;
      for (const std::string& c : k.choices) out += (out.empty() ? "" : " / ") + c;
      return out;
    }
  }
  return "";
}

std::string scene_key_default(const SceneKey& k) {
  switch (k.type) {
    case SceneKeyType::Number:
    case SceneKeyType::Integer:
      return format_number(k.default_number);
    case SceneKeyType::Switch:
      return k.default_switch ? "true" : "false";
    case SceneKeyType::Text:
      return k.default_text.empty() ? "(none)" : k.default_text;
  }
  return "";
}

std::string scene_key_tooltip(const SceneKey& k) {
  const bool numeric = k.type == SceneKeyType::Number || k.type == SceneKeyType::Integer;
  return k.description + "\n" + k.key + ": " + scene_key_range(k) +
         (numeric && !k.unit.empty() ? " " + k.unit : "") + ", default " + scene_key_default(k);
}

std::string scene_keys_markdown() {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const SceneKey& k : scene_keys())
    out += "| `" + k.key + "` | " + k.unit + " | " + scene_key_range(k) + " | " +
           scene_key_default(k) + " | " + k.description + " |\n";
  return out;
}

}  // namespace nimbus
