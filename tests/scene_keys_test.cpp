// Every scene key, from the key table, at the edges of its range and in its own field:
//   - min and max load; min - eps and max + eps (the next whole number for integer keys) fail
//     with an error naming the key, from a file and from --set alike; integer keys reject
//     fractions; switches and text keys reject the wrong JSON type;
//   - each key, set alone to a value no other key holds, lands in its own Scene member, read
//     here through a hand-written list of members (not the loader's own table), and leaves
//     every other member at its default; saving writes it back under its own name.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <variant>

#include "io/scene.h"

namespace nimbus {
namespace {

using Field = std::variant<float*, bool*, std::string*>;

// Every key's member, written out by hand: a key wired to another key's member is caught by
// comparing the two wirings.
const std::vector<std::pair<std::string, std::function<Field(Scene&)>>>& members() {
  static const std::vector<std::pair<std::string, std::function<Field(Scene&)>>> list = {
      {"camera.east_km", [](Scene& s) -> Field { return &s.camera.east_km; }},
      {"camera.north_km", [](Scene& s) -> Field { return &s.camera.north_km; }},
      {"camera.altitude_m", [](Scene& s) -> Field { return &s.camera.altitude_m; }},
      {"camera.fov_deg", [](Scene& s) -> Field { return &s.camera.fov_deg; }},
      {"camera.yaw_deg", [](Scene& s) -> Field { return &s.camera.yaw_deg; }},
      {"camera.pitch_deg", [](Scene& s) -> Field { return &s.camera.pitch_deg; }},
      {"path.yaw_dps", [](Scene& s) -> Field { return &s.path.yaw_dps; }},
      {"path.pitch_dps", [](Scene& s) -> Field { return &s.path.pitch_dps; }},
      {"path.forward_mps", [](Scene& s) -> Field { return &s.path.forward_mps; }},
      {"path.frame_s", [](Scene& s) -> Field { return &s.path.frame_s; }},
      {"sun.elevation_deg", [](Scene& s) -> Field { return &s.sun.elevation_deg; }},
      {"sun.azimuth_deg", [](Scene& s) -> Field { return &s.sun.azimuth_deg; }},
      {"sun.intensity", [](Scene& s) -> Field { return &s.sun.intensity; }},
      {"time_s", [](Scene& s) -> Field { return &s.time_s; }},
      {"wind.speed_mps", [](Scene& s) -> Field { return &s.wind.speed_mps; }},
      {"wind.direction_deg", [](Scene& s) -> Field { return &s.wind.direction_deg; }},
      {"wind.skew_m", [](Scene& s) -> Field { return &s.wind.skew_m; }},
      {"wind.updraft_mps", [](Scene& s) -> Field { return &s.wind.updraft_mps; }},
      {"clouds.bottom_km", [](Scene& s) -> Field { return &s.clouds.bottom_km; }},
      {"clouds.top_km", [](Scene& s) -> Field { return &s.clouds.top_km; }},
      {"clouds.coverage", [](Scene& s) -> Field { return &s.clouds.coverage; }},
      {"clouds.density", [](Scene& s) -> Field { return &s.clouds.density; }},
      {"clouds.extinction_per_km", [](Scene& s) -> Field { return &s.clouds.extinction_per_km; }},
      {"clouds.erosion", [](Scene& s) -> Field { return &s.clouds.erosion; }},
      {"clouds.profiles", [](Scene& s) -> Field { return &s.clouds.profiles; }},
      {"clouds.genus_type", [](Scene& s) -> Field { return &s.clouds.genus_type; }},
      {"noise.base_period_km", [](Scene& s) -> Field { return &s.noise.base_period_km; }},
      {"noise.detail_period_km", [](Scene& s) -> Field { return &s.noise.detail_period_km; }},
      {"noise.curl_period_km", [](Scene& s) -> Field { return &s.noise.curl_period_km; }},
      {"noise.curl_strength_m", [](Scene& s) -> Field { return &s.noise.curl_strength_m; }},
      {"weather.period_km", [](Scene& s) -> Field { return &s.weather.period_km; }},
      {"weather.cells", [](Scene& s) -> Field { return &s.weather.cells; }},
      {"weather.seed", [](Scene& s) -> Field { return &s.weather.seed; }},
      {"weather.coverage_bias", [](Scene& s) -> Field { return &s.weather.coverage_bias; }},
      {"weather.precipitation_bias",
       [](Scene& s) -> Field { return &s.weather.precipitation_bias; }},
      {"weather.type_bias", [](Scene& s) -> Field { return &s.weather.type_bias; }},
      {"weather.image", [](Scene& s) -> Field { return &s.weather.image; }},
      {"weather.transition_s", [](Scene& s) -> Field { return &s.weather.transition_s; }},
      {"sky.model", [](Scene& s) -> Field { return &s.sky.model; }},
      {"light.eccentricity", [](Scene& s) -> Field { return &s.light.eccentricity; }},
      {"light.silver_intensity", [](Scene& s) -> Field { return &s.light.silver_intensity; }},
      {"light.silver_spread", [](Scene& s) -> Field { return &s.light.silver_spread; }},
      {"light.powder", [](Scene& s) -> Field { return &s.light.powder; }},
      {"light.ambient", [](Scene& s) -> Field { return &s.light.ambient; }},
      {"light.ambient_occlusion", [](Scene& s) -> Field { return &s.light.ambient_occlusion; }},
      {"light.precipitation_absorption",
       [](Scene& s) -> Field { return &s.light.precipitation_absorption; }},
      {"light.multiple_scattering", [](Scene& s) -> Field { return &s.light.multiple_scattering; }},
      {"light.soft_beer", [](Scene& s) -> Field { return &s.light.soft_beer; }},
      {"light.normalised_phase", [](Scene& s) -> Field { return &s.light.normalised_phase; }},
      {"light.octaves", [](Scene& s) -> Field { return &s.light.octaves; }},
      {"light.octave_extinction", [](Scene& s) -> Field { return &s.light.octave_extinction; }},
      {"light.octave_contribution", [](Scene& s) -> Field { return &s.light.octave_contribution; }},
      {"light.octave_eccentricity", [](Scene& s) -> Field { return &s.light.octave_eccentricity; }},
      {"light.cone_length_m", [](Scene& s) -> Field { return &s.light.cone_length_m; }},
      {"march.min_steps", [](Scene& s) -> Field { return &s.march.min_steps; }},
      {"march.max_steps", [](Scene& s) -> Field { return &s.march.max_steps; }},
      {"march.max_distance_km", [](Scene& s) -> Field { return &s.march.max_distance_km; }},
      {"march.end_transmittance", [](Scene& s) -> Field { return &s.march.end_transmittance; }},
      {"march.jitter", [](Scene& s) -> Field { return &s.march.jitter; }},
      {"cirrus.coverage", [](Scene& s) -> Field { return &s.cirrus.coverage; }},
      {"cirrus.altitude_km", [](Scene& s) -> Field { return &s.cirrus.altitude_km; }},
      {"cirrus.period_km", [](Scene& s) -> Field { return &s.cirrus.period_km; }},
      {"sky.ground_albedo", [](Scene& s) -> Field { return &s.sky.ground_albedo; }},
      {"sky.turbidity", [](Scene& s) -> Field { return &s.sky.turbidity; }},
      {"sky.ozone", [](Scene& s) -> Field { return &s.sky.ozone; }},
      {"sky.planet_radius_km", [](Scene& s) -> Field { return &s.sky.planet_radius_km; }},
      {"optimise.early_termination",
       [](Scene& s) -> Field { return &s.optimise.early_termination; }},
      {"optimise.adaptive_steps", [](Scene& s) -> Field { return &s.optimise.adaptive_steps; }},
      {"optimise.empty_space_skipping",
       [](Scene& s) -> Field { return &s.optimise.empty_space_skipping; }},
      {"optimise.cheap_sampling", [](Scene& s) -> Field { return &s.optimise.cheap_sampling; }},
      {"optimise.cheap_lighting", [](Scene& s) -> Field { return &s.optimise.cheap_lighting; }},
      {"optimise.light_volume", [](Scene& s) -> Field { return &s.optimise.light_volume; }},
      {"optimise.occupied_band", [](Scene& s) -> Field { return &s.optimise.occupied_band; }},
      {"temporal.enabled", [](Scene& s) -> Field { return &s.temporal.enabled; }},
      {"temporal.block", [](Scene& s) -> Field { return &s.temporal.block; }},
      {"temporal.blend", [](Scene& s) -> Field { return &s.temporal.blend; }},
      {"temporal.clip_sigma", [](Scene& s) -> Field { return &s.temporal.clip_sigma; }},
      {"god_rays.enabled", [](Scene& s) -> Field { return &s.god_rays.enabled; }},
      {"god_rays.strength", [](Scene& s) -> Field { return &s.god_rays.strength; }},
      {"god_rays.samples", [](Scene& s) -> Field { return &s.god_rays.samples; }},
      {"lightning.enabled", [](Scene& s) -> Field { return &s.lightning.enabled; }},
      {"lightning.rate_per_min", [](Scene& s) -> Field { return &s.lightning.rate_per_min; }},
      {"lightning.intensity", [](Scene& s) -> Field { return &s.lightning.intensity; }},
      {"lightning.temperature_k", [](Scene& s) -> Field { return &s.lightning.temperature_k; }},
      {"lightning.seed", [](Scene& s) -> Field { return &s.lightning.seed; }},
      {"lightning.east_km", [](Scene& s) -> Field { return &s.lightning.east_km; }},
      {"lightning.north_km", [](Scene& s) -> Field { return &s.lightning.north_km; }},
      {"lightning.radius_km", [](Scene& s) -> Field { return &s.lightning.radius_km; }},
      {"tonemap.exposure", [](Scene& s) -> Field { return &s.tonemap.exposure; }},
      {"tonemap.auto_exposure", [](Scene& s) -> Field { return &s.tonemap.auto_exposure; }},
  };
  return list;
}

// Two keys that must agree (clouds.top_km >= clouds.bottom_km + 0.2, march.max_steps >=
// march.min_steps, light.octave_extinction <= light.octave_contribution): testing one at its edges,
// the other is set to where both edges are legal.
const std::map<std::string, std::pair<std::string, double>> k_companion = {
    {"clouds.bottom_km", {"clouds.top_km", 15}},
    {"clouds.top_km", {"clouds.bottom_km", 0.1}},
    {"march.min_steps", {"march.max_steps", 1024}},
    {"march.max_steps", {"march.min_steps", 4}},
    {"light.octave_extinction", {"light.octave_contribution", 1}},
    {"light.octave_contribution", {"light.octave_extinction", 0}},
};

// {"a": {"b": value}} for key "a.b"; {"time_s": value} for the one key without a group.
nlohmann::json scene_with(const std::string& key, const nlohmann::json& value) {
  nlohmann::json doc = nlohmann::json::object();
  auto set = [&](const std::string& k, const nlohmann::json& v) {
    const size_t dot = k.find('.');
    if (dot == std::string::npos)
      doc[k] = v;
    else
      doc[k.substr(0, dot)][k.substr(dot + 1)] = v;
  };
  if (auto c = k_companion.find(key); c != k_companion.end())
    set(c->second.first, c->second.second);
  set(key, value);
  return doc;
}

// The error loading `value` into `key` from a file, and from --set; "" when it loads.
std::pair<std::string, std::string> load_errors(const std::string& key,
                                                const nlohmann::json& value) {
  std::pair<std::string, std::string> out;
  try {
    parse_scene(scene_with(key, value).dump(), "test.json");
  } catch (const SceneError& e) {
    out.first = e.what();
  }
  try {
    Scene s = scene_defaults();
    if (auto c = k_companion.find(key); c != k_companion.end()) {
      char companion[64];
      std::snprintf(companion, sizeof companion, "%.17g", c->second.second);
      apply_overrides(s, {c->second.first + "=" + companion});
    }
    apply_overrides(s, {key + "=" + value.dump()});
  } catch (const SceneError& e) {
    out.second = e.what();
  }
  return out;
}

void expect_loads(const std::string& key, const nlohmann::json& value) {
  auto [file, set] = load_errors(key, value);
  EXPECT_EQ(file, "") << key << " = " << value.dump() << " should load from a file";
  EXPECT_EQ(set, "") << key << " = " << value.dump() << " should load from --set";
}

void expect_rejected(const std::string& key, const nlohmann::json& value) {
  auto [file, set] = load_errors(key, value);
  const std::string named = "key '" + key + "'";
  EXPECT_NE(file.find(named), std::string::npos)
      << key << " = " << value.dump() << " from a file: got '" << file << "'";
  EXPECT_NE(set.find(named), std::string::npos)
      << key << " = " << value.dump() << " from --set: got '" << set << "'";
}

TEST(SceneKeyRanges, EveryKeyLoadsAtItsEdgesAndFailsJustOutside) {
  int numbers = 0, integers = 0, switches = 0, texts = 0;
  for (const SceneKey& k : scene_keys()) {
    SCOPED_TRACE(k.key);
    switch (k.type) {
      case SceneKeyType::Number: {
        ASSERT_LT(k.min, k.max);
        const double eps = 1e-3 * (k.max - k.min);
        expect_loads(k.key, k.min);
        expect_loads(k.key, k.max);
        expect_rejected(k.key, k.min - eps);
        expect_rejected(k.key, k.max + eps);
        expect_rejected(k.key, "1");
        ++numbers;
        break;
      }
      case SceneKeyType::Integer: {
        ASSERT_EQ(std::floor(k.min), k.min);
        ASSERT_EQ(std::floor(k.max), k.max);
        expect_loads(k.key, int64_t(k.min));
        expect_loads(k.key, int64_t(k.max));
        expect_rejected(k.key, int64_t(k.min) - 1);
        expect_rejected(k.key, int64_t(k.max) + 1);
        expect_rejected(k.key, k.min + 0.5);  // within range, not whole
        ++integers;
        break;
      }
      case SceneKeyType::Switch:
        expect_loads(k.key, true);
        expect_loads(k.key, false);
        expect_rejected(k.key, 1);
        ++switches;
        break;
      case SceneKeyType::Text:
        expect_rejected(k.key, 3);
        // A choice key takes each of its choices and nothing else.
        for (const std::string& choice : k.choices) expect_loads(k.key, choice);
        if (!k.choices.empty()) expect_rejected(k.key, "not-a-choice");
        ++texts;
        break;
    }
  }
  // The table's key kinds, so a loop over nothing cannot pass.
  EXPECT_GE(numbers, 40);
  EXPECT_GE(integers, 5);
  EXPECT_GE(switches, 8);
  EXPECT_GE(texts, 1);
}

TEST(SceneKeyRanges, TheHandWrittenMemberListCoversEveryKey) {
  std::set<std::string> table, listed;
  for (const SceneKey& k : scene_keys()) table.insert(k.key);
  for (const auto& [key, field] : members()) EXPECT_TRUE(listed.insert(key).second) << key;
  EXPECT_EQ(listed, table);
}

// A value for key number `index` that no other key's default or distinct value equals: the
// range's point at 0.1 + 0.8 * (index + 1) / (n + 2), whole for integer keys (chosen so integer
// ranges stay distinct from their defaults).
double distinctive(const SceneKey& k, size_t index, size_t n) {
  double v = k.min + (k.max - k.min) * (0.1 + 0.8 * double(index + 1) / double(n + 2));
  if (k.type == SceneKeyType::Integer) v = std::round(v);
  if (v == k.default_number)
    v = k.type == SceneKeyType::Integer ? v + 1 : v + 1e-3 * (k.max - k.min);
  return v;
}

std::string state(Scene& s, const std::function<Field(Scene&)>& member) {
  Field f = member(s);
  if (auto* p = std::get_if<float*>(&f)) return std::to_string(**p);
  if (auto* p = std::get_if<bool*>(&f)) return **p ? "true" : "false";
  return *std::get<std::string*>(f);
}

TEST(SceneKeyRanges, EachKeyLandsInItsOwnMemberAndNowhereElse) {
  const auto& keys = scene_keys();
  std::map<std::string, const SceneKey*> by_name;
  for (const SceneKey& k : keys) by_name[k.key] = &k;
  Scene defaults = scene_defaults();
  for (size_t i = 0; i < members().size(); ++i) {
    const auto& [key, member] = members()[i];
    ASSERT_TRUE(by_name.count(key)) << key;
    const SceneKey& k = *by_name[key];
    // A key of a pair moves its partner out of the way (and the partner is not compared).
    const auto companion = k_companion.find(key);
    const std::string partner = companion == k_companion.end() ? "" : companion->second.first;
    nlohmann::json value;
    switch (k.type) {
      case SceneKeyType::Number:
      case SceneKeyType::Integer:
        value = distinctive(k, i, members().size());
        if (key == "temporal.block") value = 4;  // 2 (the default) or 4 only
        break;
      case SceneKeyType::Switch:
        value = !k.default_switch;
        break;
      case SceneKeyType::Text:
        // A choice key takes its last choice (not the default, the first); a path anything.
        value = k.choices.empty() ? "distinctive-" + std::to_string(i) + ".png" : k.choices.back();
        break;
    }
    Scene s = parse_scene(scene_with(key, value).dump(), "test.json");
    // Its own member holds the value...
    Field f = member(s);
    if (auto* p = std::get_if<float*>(&f)) {
      EXPECT_EQ(**p, float(value.get<double>())) << key;
    } else if (auto* p = std::get_if<bool*>(&f)) {
      EXPECT_EQ(**p, value.get<bool>()) << key;
    } else {
      EXPECT_EQ(*std::get<std::string*>(f), value.get<std::string>()) << key;
    }
    // ...every other member is still at its default...
    for (const auto& [other, other_member] : members())
      if (other != key && other != partner) {
        EXPECT_EQ(state(s, other_member), state(defaults, other_member))
            << "setting " << key << " changed " << other;
      }
    // ...and saving writes the value back under the key's own name.
    nlohmann::json saved = nlohmann::json::parse(scene_to_json(s));
    nlohmann::json::json_pointer where(
        "/" + (key.find('.') == std::string::npos
                   ? key
                   : key.substr(0, key.find('.')) + "/" + key.substr(key.find('.') + 1)));
    ASSERT_TRUE(saved.contains(where)) << key << " missing from " << saved.dump();
    if (value.is_number()) {
      EXPECT_FLOAT_EQ(saved[where].get<float>(), float(value.get<double>())) << key;
    } else {
      EXPECT_EQ(saved[where], value) << key;
    }
  }
}

}  // namespace
}  // namespace nimbus
