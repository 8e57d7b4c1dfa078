#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "io/scene.h"
#include "scene_error.h"

namespace nimbus {
namespace {

TEST(Scene, MissingKeysTakeTheDocumentedDefaults) {
  Scene s = parse_scene(R"({"sun": {"elevation_deg": 5}})", "test.json");
  EXPECT_FLOAT_EQ(s.sun.elevation_deg, 5);
  // Every key's default is inside its own range.
  for (const SceneKey& k : scene_keys()) {
    if (k.type != SceneKeyType::Number && k.type != SceneKeyType::Integer) continue;
    EXPECT_GE(k.default_number, k.min) << k.key;
    EXPECT_LE(k.default_number, k.max) << k.key;
  }
  EXPECT_FLOAT_EQ(s.camera.fov_deg, 60);
  EXPECT_FLOAT_EQ(s.tonemap.exposure, 1);
  EXPECT_TRUE(s.optimise.early_termination);
  EXPECT_TRUE(s.weather.image.empty());
}

TEST(Scene, ErrorsNameTheFileTheKeyAndTheRange) {
  EXPECT_EQ(error_of(R"({"sun": {"elevaton_deg": 5}})"),
            "test.json: unknown key 'sun.elevaton_deg'");
  EXPECT_EQ(error_of(R"({"sun": {"elevation_deg": 120}})"),
            "test.json: key 'sun.elevation_deg' = 120 is outside [-10, 90] (degrees)");
  EXPECT_EQ(error_of(R"({"camera": {"fov_deg": "wide"}})"),
            "test.json: key 'camera.fov_deg' must be a number, not string");
  EXPECT_EQ(error_of(R"({"camera": 3})"), "test.json: key 'camera' must be an object");
  EXPECT_EQ(error_of(R"([1, 2])"), "test.json: a scene must be a JSON object");
  EXPECT_EQ(error_of(R"({"description": 7})"), "test.json: key 'description' must be a string");
  EXPECT_NE(error_of("{\"sun\": {").find("test.json: invalid JSON: parse error at line 1"),
            std::string::npos)
      << error_of("{\"sun\": {");
}

TEST(Scene, SwitchesTextAndWholeNumbersAreTyped) {
  EXPECT_EQ(error_of(R"({"optimise": {"cheap_lighting": 1}})"),
            "test.json: key 'optimise.cheap_lighting' must be true or false, not number");
  EXPECT_EQ(error_of(R"({"weather": {"image": 3}})"),
            "test.json: key 'weather.image' must be a string, not number");
  EXPECT_EQ(error_of(R"({"march": {"max_steps": 100.5}})"),
            "test.json: key 'march.max_steps' must be a whole number, not 100.5");
  Scene s =
      parse_scene(R"({"optimise": {"cheap_lighting": false}, "weather": {"image": "w.png"}})", "t");
  EXPECT_FALSE(s.optimise.cheap_lighting);
  EXPECT_TRUE(s.optimise.cheap_sampling);
  EXPECT_EQ(s.weather.image, "w.png");
}

TEST(Scene, RulesAcrossKeysAreChecked) {
  EXPECT_EQ(error_of(R"({"clouds": {"bottom_km": 3, "top_km": 3.1}})"),
            "test.json: clouds.top_km (3.1) must be at least 0.2 above clouds.bottom_km (3)");
  EXPECT_EQ(error_of(R"({"march": {"min_steps": 64, "max_steps": 32}})"),
            "test.json: march.max_steps (32) must not be below march.min_steps (64)");
  EXPECT_EQ(error_of(R"({"temporal": {"block": 3}})"),
            "test.json: temporal.block (3) must be 2 or 4");
  EXPECT_EQ(error_of(R"({"light": {"octave_extinction": 0.6, "octave_contribution": 0.4}})"),
            "test.json: light.octave_extinction (0.6) must not exceed light.octave_contribution "
            "(0.4)");
}

TEST(Scene, DuplicateKeysAreRefusedNamingTheKey) {
  // nlohmann keeps the last of two equal keys; a scene refuses the second, however spelt.
  EXPECT_EQ(error_of(R"({"sun": {"elevation_deg": 5, "elevation_deg": 50}})"),
            "test.json: duplicate key 'sun.elevation_deg'");
  EXPECT_EQ(error_of(R"({"sun": {"intensity": 2}, "camera": {}, "sun": {"azimuth_deg": 3}})"),
            "test.json: duplicate key 'sun'");
  EXPECT_EQ(error_of(R"({"time_s": 1, "time_s": 1})"), "test.json: duplicate key 'time_s'");
  EXPECT_EQ(error_of(R"({"description": "a", "description": "b"})"),
            "test.json: duplicate key 'description'");
  EXPECT_EQ(error_of(R"({"sun": {"intensity": 2}, "sun.intensity": 3})"),
            "test.json: duplicate key 'sun.intensity'");
  EXPECT_EQ(error_of(R"({"x": [{"k": 1}, {"k": 2, "k": 3}]})"),
            "test.json: duplicate key 'x.[].k'");
  // Equal keys in different objects are no duplicates.
  Scene s = parse_scene(R"({"sun": {"intensity": 2}, "wind": {"direction_deg": 4},
                            "camera": {"yaw_deg": 5}, "path": {"yaw_dps": 6}})",
                        "t");
  EXPECT_FLOAT_EQ(s.camera.yaw_deg, 5);
  EXPECT_FLOAT_EQ(s.path.yaw_dps, 6);
}

TEST(Scene, NumbersBeyondADoubleAreInvalidJsonNamingTheFile) {
  EXPECT_EQ(error_of(R"({"sun": {"elevation_deg": 1e309}})"),
            "test.json: invalid JSON: number overflow parsing '1e309'");
  EXPECT_EQ(error_of(R"({"time_s": -1e400})"),
            "test.json: invalid JSON: number overflow parsing '-1e400'");
  // Below the smallest double is zero, which is a number like any other.
  EXPECT_FLOAT_EQ(parse_scene(R"({"time_s": 1e-400})", "t").time_s, 0);
}

TEST(Scene, TextAfterANulByteIsNotIgnored) {
  // nlohmann would stop at the NUL and accept the scene before it.
  EXPECT_EQ(error_of(std::string(R"({"sun": {"elevation_deg": 5}})") + '\0' + "garbage"),
            "test.json: invalid JSON: a NUL byte at offset 29");
}

TEST(Scene, NestingDeeperThanAScenesIsRefused) {
  const std::string deep = std::string(32, '[') + std::string(32, ']');
  EXPECT_EQ(error_of(deep), "test.json: a scene must be a JSON object");
  EXPECT_EQ(error_of("[" + deep + "]"),
            "test.json: invalid JSON: nested deeper than 32 levels (a scene needs 2)");
  EXPECT_EQ(error_of(R"({"description": )" + std::string(100000, '[')),
            "test.json: invalid JSON: nested deeper than 32 levels (a scene needs 2)");
}

TEST(Scene, ErrorsStayOneLineWhateverTheKey) {
  EXPECT_EQ(error_of(R"({"a\nb\u0001": 1})"), "test.json: unknown key 'a\\nb\\x01'");
  const std::string e = error_of("{\"" + std::string(5000, 'k') + "\": 1}");
  EXPECT_EQ(e, "test.json: unknown key '" + std::string(80, 'k') + "...'");
}

TEST(Scene, AKeyAtTheEndOfItsRangeSavesAndLoadsAgain) {
  // 0.99 as a float is 0.9900000095...: saved with every digit, it would lie outside [0, 0.99].
  Scene s =
      parse_scene(R"({"light": {"eccentricity": 0.99}, "tonemap": {"exposure": 0.01}})", "t.json");
  const std::string saved = scene_to_json(s);
  EXPECT_NE(saved.find("\"eccentricity\": 0.99,"), std::string::npos) << saved;
  Scene back = parse_scene(saved, "saved.json");
  EXPECT_EQ(back.light.eccentricity, s.light.eccentricity);
  EXPECT_EQ(back.tonemap.exposure, s.tonemap.exposure);
}

TEST(Scene, JsonRoundTripKeepsEveryKey) {
  Scene s = embedded_scene("sunset");
  Scene back = parse_scene(scene_to_json(s), "round trip");
  EXPECT_EQ(scene_to_json(back), scene_to_json(s));
  EXPECT_FLOAT_EQ(back.sun.elevation_deg, 2.5f);
}

TEST(Scene, UnknownShippedSceneListsTheShippedOnes) {
  try {
    embedded_scene("nope");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no shipped scene 'nope'; shipped: "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cumulus"), std::string::npos);
  }
}

TEST(Scene, TheThesisScenesAreShipped) {
  for (const char* name : {"cumulus", "stratus", "stratocumulus", "rain", "sunset", "cirrus",
                           "toward-sun", "bench-horizon", "bench-40", "bench-90"})
    EXPECT_NO_THROW(embedded_scene(name)) << name;
}

TEST(Scene, MissingFileIsAClearError) {
  try {
    load_scene("/nonexistent/scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "cannot open scene file '/nonexistent/scene.json': No such file or directory");
  }
}

TEST(Scene, EveryShippedSceneLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(NIMBUS_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_scene(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 1);
  EXPECT_NO_THROW(default_scene());
}

TEST(Scene, KeyTableRendersAsMarkdown) {
  std::string md = scene_keys_markdown();
  for (const SceneKey& k : scene_keys()) EXPECT_NE(md.find("`" + k.key + "`"), std::string::npos);
}

TEST(Scene, DocsScenesPageEndsWithTheCurrentKeyTable) {
  std::ifstream in(NIMBUS_SOURCE_DIR "/docs/scenes.md");
  std::string page((std::istreambuf_iterator<char>(in)), {});
  const size_t table = page.find("| key |");
  ASSERT_NE(table, std::string::npos) << "docs/scenes.md has no key table";
  EXPECT_EQ(page.substr(table), scene_keys_markdown())
      << "docs/scenes.md is out of date: regenerate its table with `nimbus scene-keys`";
}

TEST(SceneTable, EveryKeyHasALabelAMeaningAndAKnownGroup) {
  std::set<std::string> groups, keys;
  for (const SceneKeyGroup& g : scene_key_groups()) {
    EXPECT_FALSE(g.title.empty()) << g.name;
    EXPECT_TRUE(groups.insert(g.name).second) << "group twice: " << g.name;
  }
  std::set<std::string> groups_with_keys;
  for (const SceneKey& k : scene_keys()) {
    EXPECT_TRUE(keys.insert(k.key).second) << "key twice: " << k.key;
    EXPECT_FALSE(k.label.empty()) << k.key;
    EXPECT_FALSE(k.description.empty()) << k.key;
    EXPECT_TRUE(groups.count(k.group)) << k.key << " is in no group";
    groups_with_keys.insert(k.group);
    // The key's prefix is its group (the one key without a prefix is time_s).
    const std::string prefix = k.key.substr(0, k.key.find('.'));
    if (k.key.find('.') != std::string::npos) {
      EXPECT_EQ(prefix, k.group) << k.key;
    }
  }
  EXPECT_EQ(groups_with_keys, groups) << "a group without keys";
  EXPECT_TRUE(keys.count("path.frame_s"));
  EXPECT_TRUE(keys.count("time_s"));
}

TEST(SceneTable, TooltipGivesMeaningRangeUnitAndDefault) {
  std::map<std::string, std::string> tooltips;
  for (const SceneKey& k : scene_keys()) tooltips[k.key] = scene_key_tooltip(k);
  EXPECT_EQ(tooltips["clouds.coverage"],
            "scales the weather map's coverage\nclouds.coverage: 0 – 2 x, default 1");
  EXPECT_EQ(tooltips["march.max_steps"],
            "steps of the longest (horizon) rays\nmarch.max_steps: 8 – 1024, whole, default 96");
  EXPECT_EQ(tooltips["march.jitter"],
            "Halton-jitter the ray start per frame\nmarch.jitter: true / false, default true");
}

std::string override_error(const std::vector<std::string>& sets) {
  try {
    Scene s = default_scene();
    apply_overrides(s, sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneOverrides, SetEqualsTheKeyInAFile) {
  Scene file = parse_scene(
      R"({"clouds": {"coverage": 0.3}, "march": {"max_steps": 64, "jitter": false},
          "path": {"frame_s": 0.1}, "time_s": 12.5})",
      "t.json");
  Scene set = scene_defaults();
  apply_overrides(set, {"clouds.coverage=0.3", "march.max_steps=64", "march.jitter=false",
                        "path.frame_s=0.1", "time_s=12.5"});
  EXPECT_EQ(scene_to_json(set), scene_to_json(file));
  EXPECT_EQ(set.clouds.coverage, 0.3f);
  EXPECT_FALSE(set.march.jitter);
}

TEST(SceneOverrides, LaterSettingsWinAndTextNeedsNoQuotes) {
  Scene s = scene_defaults();
  apply_overrides(s, {"sun.intensity=3", "sun.intensity=4", "weather.image=\"/maps/a.png\"",
                      "weather.image=/maps/b.png"});
  EXPECT_EQ(s.sun.intensity, 4.0f);
  EXPECT_EQ(s.weather.image, "/maps/b.png");
  apply_overrides(s, {"weather.image=rel.png"});
  EXPECT_EQ(std::filesystem::path(s.weather.image), std::filesystem::absolute("rel.png"));
}

TEST(SceneOverrides, ErrorsAreTheFileErrorsNamingTheKey) {
  // The same checks and words as a key in a file, from "--set" instead of the file name.
  for (auto [json, set] : std::vector<std::pair<std::string, std::string>>{
           {R"({"sun": {"elevation_deg": 120}})", "sun.elevation_deg=120"},
           {R"({"camera": {"fov_deg": "wide"}})", "camera.fov_deg=wide"},
           {R"({"optimise": {"cheap_lighting": 1}})", "optimise.cheap_lighting=1"},
           {R"({"march": {"max_steps": 100.5}})", "march.max_steps=100.5"},
           {R"({"weather": {"image": 3}})", "weather.image=3"},
           {R"({"clouds": {"bottom_km": 5}})", "clouds.bottom_km=5"}}) {
    std::string from_file = error_of(json);
    ASSERT_EQ(from_file.rfind("test.json: ", 0), 0u) << json;
    EXPECT_EQ(override_error({set}), "--set: " + from_file.substr(11)) << set;
  }
  EXPECT_EQ(override_error({"sun.elevaton_deg=5"}), "--set: unknown key 'sun.elevaton_deg'");
  EXPECT_EQ(override_error({"sun"}), "--set: 'sun' is not KEY=VALUE (e.g. clouds.coverage=0.3)");
  EXPECT_EQ(override_error({"=3"}), "--set: '=3' is not KEY=VALUE (e.g. clouds.coverage=0.3)");
  EXPECT_EQ(override_error({"sun=3"}), "--set: unknown key 'sun'");
  EXPECT_EQ(override_error({"clouds.coverage="}),
            "--set: key 'clouds.coverage' must be a number, not string");
}

}  // namespace
}  // namespace nimbus
