// A scene's weather_states: parsing, the strict checks (one line each, naming the state and the
// field), the save that keeps them, and the schedule that turns a scene time into two states and
// a progress. GPU-free.
#include <gtest/gtest.h>

#include "io/scene.h"
#include "io/weather_states.h"
#include "scene_error.h"

namespace nimbus {
namespace {

constexpr const char* k_two_states = R"({
  "weather": {"seed": 5, "cells": 6, "transition_s": 100},
  "weather_states": [{"at_s": 0, "coverage_bias": -0.3},
                     {"at_s": 200, "seed": 9, "precipitation_bias": 0.5},
                     {"at_s": 400, "image": "front.png"}]})";

TEST(WeatherStates, StatesStartFromTheSceneWeatherKeys) {
  Scene s = parse_scene(k_two_states, "test.json");
  ASSERT_EQ(s.weather_states.size(), 3u);
  const Scene::Weather& a = s.weather_states[0].weather;
  EXPECT_FLOAT_EQ(s.weather_states[0].at_s, 0);
  EXPECT_FLOAT_EQ(a.coverage_bias, -0.3f);
  EXPECT_FLOAT_EQ(a.seed, 5);  // the scene's
  EXPECT_FLOAT_EQ(a.cells, 6);
  const Scene::Weather& b = s.weather_states[1].weather;
  EXPECT_FLOAT_EQ(b.seed, 9);
  EXPECT_FLOAT_EQ(b.coverage_bias, 0);
  EXPECT_FLOAT_EQ(b.precipitation_bias, 0.5f);
  EXPECT_TRUE(b.image.empty());
  EXPECT_EQ(s.weather_states[2].weather.image, "front.png");
  EXPECT_TRUE(parse_scene("{}", "test.json").weather_states.empty());
}

TEST(WeatherStates, BadStatesAreOneClearLine) {
  EXPECT_EQ(error_of(R"({"weather_states": {"at_s": 0}})"),
            "test.json: key 'weather_states' must be an array of objects, not object");
  EXPECT_EQ(error_of(R"({"weather_states": []})"),
            "test.json: weather_states lists 0 states; it takes 1 to 8");
  EXPECT_EQ(error_of(R"({"weather_states": [1]})"),
            "test.json: weather_states[0] must be an object such as {\"at_s\": 0, \"seed\": 3}, "
            "not number");
  EXPECT_EQ(error_of(R"({"weather_states": [{"seed": 3}]})"),
            "test.json: weather_states[0]: 'at_s' (when the state begins) is missing");
  EXPECT_EQ(
      error_of(R"({"weather_states": [{"at_s": -1}]})"),
      "test.json: weather_states[0]: 'at_s' must be a number of seconds in [0, 1e+06], not -1");
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0, "sed": 3}]})"),
            "test.json: weather_states[0]: unknown field 'sed' (a state takes at_s, cells, seed, "
            "coverage_bias, precipitation_bias, type_bias, image)");
  // The tile size and the transition are the scene's: not a state's fields.
  EXPECT_NE(error_of(R"({"weather_states": [{"at_s": 0, "period_km": 30}]})")
                .find("unknown field 'period_km'"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0, "coverage_bias": 2}]})"),
            "test.json: weather_states[0]: key 'weather.coverage_bias' = 2 is outside [-1, 1]");
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0, "seed": 1.5}]})"),
            "test.json: weather_states[0]: key 'weather.seed' must be a whole number, not 1.5");
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0, "image": "a.png", "seed": 2}]})"),
            "test.json: weather_states[0]: gives an image and generated fields; a state is one "
            "or the other");
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0, "seed": 2, "seed": 3}]})"),
            "test.json: duplicate key 'weather_states.[].seed'");
  std::string nine = R"({"weather": {"transition_s": 1}, "weather_states": [)";
  for (int i = 0; i < 9; ++i) {
    if (i) nine += ",";
    nine += R"({"at_s": )";
    nine += std::to_string(i * 10);
    nine += "}";
  }
  EXPECT_EQ(error_of(nine + "]}"), "test.json: weather_states lists 9 states; it takes 1 to 8");
}

TEST(WeatherStates, TimesMustBeSortedAndATransitionApart) {
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 600}, {"at_s": 600}]})"),
            "test.json: weather_states[1].at_s (600) must be after weather_states[0].at_s (600)");
  // The first state holds from the start: the second may begin at once.
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0}, {"at_s": 10}]})"), "");
  // A state begins only once the one before is in full.
  EXPECT_EQ(error_of(R"({"weather_states": [{"at_s": 0}, {"at_s": 10}, {"at_s": 100}]})"),
            "test.json: weather_states[2].at_s (100) must be at least weather.transition_s (300) "
            "after weather_states[1].at_s (10)");
  EXPECT_EQ(error_of(R"({"weather": {"transition_s": 90},
                         "weather_states": [{"at_s": 0}, {"at_s": 10}, {"at_s": 100}]})"),
            "");
  // --set weather.transition_s is checked against the states too.
  Scene s = parse_scene(R"({"weather": {"transition_s": 90},
                            "weather_states": [{"at_s": 0}, {"at_s": 10}, {"at_s": 100}]})",
                        "test.json");
  try {
    apply_overrides(s, {"weather.transition_s=150"});
    ADD_FAILURE() << "a transition longer than the states' gap was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set: weather_states[2].at_s (100) must be at least weather.transition_s (150) "
              "after weather_states[1].at_s (10)");
  }
}

TEST(WeatherStates, SavingKeepsTheList) {
  const Scene s = parse_scene(k_two_states, "test.json");
  const Scene again = parse_scene(scene_to_json(s), "saved.json");
  ASSERT_EQ(again.weather_states.size(), s.weather_states.size());
  for (size_t i = 0; i < s.weather_states.size(); ++i) {
    const Scene::Weather &a = s.weather_states[i].weather, &b = again.weather_states[i].weather;
    EXPECT_EQ(again.weather_states[i].at_s, s.weather_states[i].at_s) << i;
    EXPECT_EQ(b.seed, a.seed) << i;
    EXPECT_EQ(b.cells, a.cells) << i;
    EXPECT_EQ(b.coverage_bias, a.coverage_bias) << i;
    EXPECT_EQ(b.precipitation_bias, a.precipitation_bias) << i;
    EXPECT_EQ(b.type_bias, a.type_bias) << i;
    EXPECT_EQ(b.image, a.image) << i;
  }
  EXPECT_EQ(scene_to_json(again), scene_to_json(s));
  EXPECT_EQ(scene_to_json(scene_defaults()).find("weather_states"), std::string::npos);
}

TEST(WeatherStates, TheScheduleBlendsTwoStatesOverTheTransition) {
  const Scene s = parse_scene(k_two_states, "test.json");  // states at 0, 200, 400; 100 s each
  EXPECT_EQ(weather_blend_at(s, 0), (WeatherBlend{0, 0, 0}));
  EXPECT_EQ(weather_blend_at(s, 200), (WeatherBlend{0, 0, 0}));  // state 1 only begins
  EXPECT_EQ(weather_blend_at(s, 225), (WeatherBlend{0, 1, 0.25f}));
  EXPECT_TRUE(weather_blend_at(s, 299).transitioning());
  EXPECT_EQ(weather_blend_at(s, 300), (WeatherBlend{1, 1, 0}));  // in full
  EXPECT_EQ(weather_blend_at(s, 350), (WeatherBlend{1, 1, 0}));
  EXPECT_EQ(weather_blend_at(s, 450), (WeatherBlend{1, 2, 0.5f}));
  EXPECT_EQ(weather_blend_at(s, 1e6), (WeatherBlend{2, 2, 0}));
  // Progress only grows through a transition.
  float last = 0;
  for (double t = 200; t < 300; t += 0.5) {
    const float p = weather_blend_at(s, t).progress;
    EXPECT_GE(p, last) << t;
    last = p;
  }
  EXPECT_EQ(weather_blend_at(scene_defaults(), 50), (WeatherBlend{0, 0, 0}));
}

}  // namespace
}  // namespace nimbus
