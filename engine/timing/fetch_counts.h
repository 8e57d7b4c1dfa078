// Texture fetches of the cloud pass, derived from its work counters (gpu::CloudCounters). The
// one place that knows how many fetches each counted sample of shaders/clouds.comp makes; when
// the shader changes what a sample reads, change the constants here with it.
//
// Read off shaders/clouds.comp:
//   - a full density sample (density_at past the cheap-sampling early out; density_samples):
//     base_at's base-noise fetch (3D), the curl fetch (2D) and the detail fetch (3D);
//   - a cheap sample (cheap_density_at, or density_at's early out; cheap_samples): base_at's
//     base-noise fetch (3D) only;
//   - every locate() fetches the weather map (2D): once per march step (steps) and once per
//     light-cone sample (light_samples), whose density samples are counted above as well.
// The sky's per-ray lookups are not counted (per ray, not per sample).
//
// 3D fetches are what the probe (fetch_probe.comp) measures the device's rate of, so the fetch-
// rate fraction is of 3D fetches only; 2D fetches are reported beside it, never added in.
#pragma once

#include <cstdint>

#include "shared/gpu_params.h"

namespace nimbus {

constexpr uint64_t k_3d_fetches_per_density_sample = 2;  // base + detail
constexpr uint64_t k_3d_fetches_per_cheap_sample = 1;    // base
constexpr uint64_t k_2d_fetches_per_density_sample = 1;  // curl
constexpr uint64_t k_2d_fetches_per_step = 1;            // weather
constexpr uint64_t k_2d_fetches_per_light_sample = 1;    // weather

inline uint64_t cloud_fetches_3d(const gpu::CloudCounters& c) {
  return k_3d_fetches_per_density_sample * c.density_samples +
         k_3d_fetches_per_cheap_sample * c.cheap_samples;
}

inline uint64_t cloud_fetches_2d(const gpu::CloudCounters& c) {
  return k_2d_fetches_per_density_sample * c.density_samples + k_2d_fetches_per_step * c.steps +
         k_2d_fetches_per_light_sample * c.light_samples;
}

}  // namespace nimbus
