// Weather over time: which of a scene's weather_states a scene time shows, and how far the
// transition between two of them has gone. The weather blend pass (passes/weather_states_pass.h)
// turns that into the map; this is its schedule, on the CPU so that it is testable and every
// frame of a sequence gets it exactly.
#pragma once

#include <cstdint>

#include "io/scene.h"

namespace nimbus {

struct WeatherBlend {
  uint32_t from = 0;   // index into Scene::weather_states
  uint32_t to = 0;     // == from: the plain state `from`, nothing to blend
  float progress = 0;  // (0, 1) while from != to; 0 otherwise
  bool transitioning() const { return from != to; }
  bool operator==(const WeatherBlend&) const = default;
};

// State i begins to replace state i - 1 at its at_s and holds alone weather.transition_s later
// (the scene's check has each state begin after the one before is in full, so at most two
// blend). The first state holds from the start until the second begins. A scene without states: {0,
// 0, 0}.
WeatherBlend weather_blend_at(const Scene& scene, double time_s);

}  // namespace nimbus
