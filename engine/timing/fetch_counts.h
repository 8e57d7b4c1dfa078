// Texture fetches of the cloud passes, derived from their work counters (gpu::CloudCounters). The
// one place that knows how many fetches each counted sample makes; when a shader changes what a
// sample reads, change the constants here with it.
//
// Read off shaders/shared/cloud_density.glsl and cloud_trace.glsl (the trace) and
// shaders/light_volume.comp (the light volume, which adds its cones to the same counters):
//   - a full density sample (density_from_base past the cheap-sampling early out;
//     density_samples): base_at's base-noise fetch (3D), the curl fetch (2D) and the detail
//     fetch (3D);
//   - a cheap sample (density_from_base's early out, or a step of empty-space skipping;
//     cheap_samples): base_at's base-noise fetch (3D) only;
//   - every locate() fetches the weather map (2D): once per march step (steps) and once per
//     light-cone sample (light_samples), whose density samples are counted above as well;
//   - a read of the light volume (volume_samples): one trilinear fetch (3D), which stands for
//     the cone's far samples.
// Not counted (per ray or per lit step, not per sample; a few per cent of the whole): the aerial
// perspective (3D) and the sky irradiance once per ray, the transmittance LUT once per lit step,
// and the profile LUT of scenes that name one.
//
// 3D fetches are what the probe (fetch_probe.comp) measures the device's rate of, so the fetch-
// rate fraction is of 3D fetches only; 2D fetches are reported beside it, and priced at the 2D
// probe's rate (fetch_probe_2d.comp) in the fetch-time share (timing/bench_report.h).
#pragma once

#include <cstdint>

#include "shared/gpu_params.h"

namespace nimbus {

constexpr uint64_t k_3d_fetches_per_density_sample = 2;  // base + detail
constexpr uint64_t k_3d_fetches_per_cheap_sample = 1;    // base
constexpr uint64_t k_3d_fetches_per_volume_sample = 1;   // the light volume
constexpr uint64_t k_2d_fetches_per_density_sample = 1;  // curl
constexpr uint64_t k_2d_fetches_per_step = 1;            // weather
constexpr uint64_t k_2d_fetches_per_light_sample = 1;    // weather

inline uint64_t cloud_fetches_3d(const gpu::CloudCounters& c) {
  return k_3d_fetches_per_density_sample * c.density_samples +
         k_3d_fetches_per_cheap_sample * c.cheap_samples +
         k_3d_fetches_per_volume_sample * c.volume_samples;
}

inline uint64_t cloud_fetches_2d(const gpu::CloudCounters& c) {
  return k_2d_fetches_per_density_sample * c.density_samples + k_2d_fetches_per_step * c.steps +
         k_2d_fetches_per_light_sample * c.light_samples;
}

}  // namespace nimbus
