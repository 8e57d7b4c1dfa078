// The demo's "save as": only the keys that differ from the table's defaults are written, the
// saved file loads back to the same scene, and a relative weather image still points at its file
// from the folder the scene is saved in.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "ui/scene_changes.h"

namespace nimbus {
namespace {

TEST(SceneChanges, DefaultsWriteNothing) {
  EXPECT_EQ(scene_changes_json(scene_defaults(), "."), "{}\n");
}

TEST(SceneChanges, OnlyChangedKeysAndTheyLoadBack) {
  Scene s = scene_defaults();
  s.clouds.coverage = 0.3f;
  s.sun.elevation_deg = 7;
  s.march.jitter = false;
  auto doc = nlohmann::json::parse(scene_changes_json(s, "."));
  EXPECT_EQ(doc, nlohmann::json::parse(
                     R"({"sun": {"elevation_deg": 7}, "clouds": {"coverage": 0.3},
                         "march": {"jitter": false}})"));
  Scene back = parse_scene(scene_changes_json(s, "."), "saved");
  EXPECT_EQ(scene_to_json(back), scene_to_json(s));
}

TEST(SceneChanges, ShippedSceneRoundTrips) {
  for (const std::string& name : embedded_scene_names()) {
    Scene s = embedded_scene(name);
    Scene back = parse_scene(scene_changes_json(s, "."), name);
    EXPECT_EQ(scene_to_json(back), scene_to_json(s)) << name;
  }
}

TEST(SceneChanges, WeatherImageFollowsTheSavedFile) {
  Scene s = scene_defaults();
  s.folder = "maps";
  s.weather.image = "w.png";
  auto doc = nlohmann::json::parse(scene_changes_json(s, "scenes/mine"));
  EXPECT_EQ(doc["weather"]["image"], "../../maps/w.png");
}

}  // namespace
}  // namespace nimbus
