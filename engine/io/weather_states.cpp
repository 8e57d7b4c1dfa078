#include "io/weather_states.h"

#include <algorithm>

namespace nimbus {

WeatherBlend weather_blend_at(const Scene& scene, double time_s) {
  const auto& states = scene.weather_states;
  uint32_t last = 0;  // the latest state that has begun
  for (uint32_t i = 1; i < states.size(); ++i)
    if (time_s >= states[i].at_s) last = i;
  if (last == 0) return {};
  const double progress = (time_s - states[last].at_s) / scene.weather.transition_s;
  if (progress <= 0) return {last - 1, last - 1, 0};
  if (progress >= 1) return {last, last, 0};
  return {last - 1, last, static_cast<float>(progress)};
}

}  // namespace nimbus
