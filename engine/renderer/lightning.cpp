#include "renderer/lightning.h"

#include <algorithm>
#include <cmath>

#include "shared/cloud_math.h"

namespace nimbus {
namespace {

// A well-mixed 32-bit hash (lowbias32) of a few words, and a uniform number in [0, 1) from it.
uint32_t mix32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
uint32_t hash(uint32_t a, uint32_t b, uint32_t c) {
  return mix32(a ^ mix32(b ^ mix32(c + 0x9e3779b9U)));
}
double unit(uint32_t h) {
  return double(h >> 8) / double(1u << 24);
}

// Light within this irradiance (scene units; the sun's is ~20, the sky's on a cloud ~1) of zero
// is left out: it sets how far a bolt reaches.
constexpr float k_least_irradiance = 0.2f;
constexpr float k_max_reach_m = 15000.0f;

}  // namespace

float flash_envelope(double t, uint32_t strike) {
  if (t < 0.0 || t >= k_flash_s) return 0.0f;
  const double decay_s = 0.05, rise_s = 0.004;
  const int restrikes = 1 + int(mix32(strike) % 3u);
  double sum = 0.0, offset = 0.0, amplitude = 1.0;
  for (int i = 0; i <= restrikes; ++i) {
    const double since = t - offset;
    if (since >= 0.0) sum += amplitude * std::min(since / rise_s, 1.0) * std::exp(-since / decay_s);
    const uint32_t h = hash(strike, uint32_t(i), 1u);
    offset += 0.025 + 0.025 * unit(h);
    amplitude = 0.4 + 0.5 * unit(mix32(h));
  }
  // The continuing current's glow, and a 50 ms fade to exactly dark at k_flash_s.
  sum += 0.15 * std::min(t / rise_s, 1.0) * std::exp(-t / 0.12);
  const double fade = std::clamp((k_flash_s - t) / 0.05, 0.0, 1.0);
  return float(std::min(sum, 1.0) * fade);
}

Strike latest_strike(const Scene& scene, uint32_t bolt, double time_s) {
  const Scene::Lightning& l = scene.lightning;
  const double slot_s = NIMBUS_MAX_BOLTS * 60.0 / double(l.rate_per_min);
  const auto seed = uint32_t(l.seed);
  auto strike_in = [&](int64_t slot) {
    const uint32_t s = hash(seed, bolt, uint32_t(uint64_t(slot)));
    Strike out;
    out.seed = s;
    out.time_s = (double(slot) + unit(s) * std::max(1.0 - k_flash_s / slot_s, 0.0)) * slot_s;
    const double angle = 2.0 * 3.14159265358979 * unit(mix32(s ^ 1u));
    const double radius = l.radius_km * 1000.0 * std::sqrt(unit(mix32(s ^ 2u)));
    const glm::vec2 xz(float(l.east_km * 1000.0 + radius * std::cos(angle)),
                       float(-l.north_km * 1000.0 + radius * std::sin(angle)));
    const float bottom = scene.clouds.bottom_km * 1000.0f, top = scene.clouds.top_km * 1000.0f;
    const float height = bottom + float(0.2 + 0.3 * unit(mix32(s ^ 3u))) * (top - bottom);
    out.position = glm::vec3(xz.x, gpu::world_y_at_height(xz, height), xz.y);
    return out;
  };
  const auto slot = int64_t(std::floor(time_s / slot_s));
  Strike now = strike_in(slot);
  return now.time_s <= time_s ? now : strike_in(slot - 1);
}

glm::vec3 blackbody_color(float kelvin) {
  auto planck = [&](double nm) {
    const double l = nm * 1e-9, c2 = 1.4388e-2;  // second radiation constant (m K)
    return 1.0 / (l * l * l * l * l * (std::exp(c2 / (l * kelvin)) - 1.0));
  };
  const glm::dvec3 c(planck(610.0), planck(550.0), planck(465.0));
  const double y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
  return glm::vec3(c / y);
}

gpu::LightningBlock make_lightning_block(const Scene& scene) {
  gpu::LightningBlock b{};
  const Scene::Lightning& l = scene.lightning;
  if (!l.enabled || l.intensity <= 0.0f) return b;
  // lightning.intensity is the irradiance at 1 km; the shader divides by the distance in metres.
  const float at_one_metre = l.intensity * 1e6f;
  for (uint32_t k = 0; k < NIMBUS_MAX_BOLTS; ++k) {
    const Strike s = latest_strike(scene, k, scene.time_s);
    const float w = at_one_metre * flash_envelope(scene.time_s - s.time_s, s.seed);
    b.bolts[k] = glm::vec4(s.position, w);
    b.prev_intensity[k] = w;
    if (w > 0.0f) b.lit = 1.0f;
  }
  b.color = blackbody_color(l.temperature_k);
  b.reach_m = std::min(1000.0f * std::sqrt(l.intensity / k_least_irradiance), k_max_reach_m);
  return b;
}

}  // namespace nimbus
