#include "ui/weather_canvas.h"

#include <algorithm>
#include <cmath>

namespace nimbus {

void WeatherCanvas::reset(Rgba8Image map) {
  map_ = std::move(map);
  undo_.clear();
  in_stroke_ = false;
  ++generation_;
}

void WeatherCanvas::begin_stroke() {
  if (!loaded()) return;
  undo_.push_back(map_.pixels);
  if (undo_.size() > k_undo_levels) undo_.erase(undo_.begin());
  in_stroke_ = true;
}

void WeatherCanvas::dab(float u, float v, const Brush& brush) {
  if (!loaded()) return;
  const int w = int(map_.width), h = int(map_.height);
  const float cx = u * float(w), cy = v * float(h);
  const float r = std::clamp(brush.radius, 1.0f, 256.0f);
  const float inner = r * (1.0f - std::clamp(brush.softness, 0.0f, 1.0f));
  const int channel = std::clamp(brush.channel, 0, 2);
  const float target = std::clamp(brush.value, 0.0f, 1.0f) * 255.0f;
  for (int y = int(std::floor(cy - r)); y <= int(std::ceil(cy + r)); ++y)
    for (int x = int(std::floor(cx - r)); x <= int(std::ceil(cx + r)); ++x) {
      const float d = std::hypot(float(x) + 0.5f - cx, float(y) + 0.5f - cy);
      if (d >= r) continue;
      // Full strength inside `inner`, a smoothstep down to nothing at the rim.
      float t = d <= inner ? 0.0f : (d - inner) / std::max(r - inner, 1e-6f);
      const float weight = std::clamp(brush.strength, 0.0f, 1.0f) * (1 - t * t * (3 - 2 * t));
      const int tx = ((x % w) + w) % w, ty = ((y % h) + h) % h;  // the map tiles
      uint8_t& texel = map_.pixels[(size_t(ty) * size_t(w) + size_t(tx)) * 4 + size_t(channel)];
      const float now = float(texel);
      texel = uint8_t(std::lround(std::clamp(now + (target - now) * weight, 0.0f, 255.0f)));
    }
  ++generation_;
}

bool WeatherCanvas::undo() {
  if (undo_.empty()) return false;
  map_.pixels = std::move(undo_.back());
  undo_.pop_back();
  in_stroke_ = false;
  ++generation_;
  return true;
}

}  // namespace nimbus
