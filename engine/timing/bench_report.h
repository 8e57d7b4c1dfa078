// The parts of `nimbus bench`'s report beyond the speed-ups: the device's own 3D fetch rate
// (measured by the fetch probe), the cloud pass's achieved fetch rate as a fraction of it, and
// the memory of the frame's graph per resolution. Markdown, CSV and an SVG chart, from plain
// numbers, so they can be tested without a GPU.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "shared/gpu_params.h"
#include "timing/profile_result.h"

namespace nimbus {

// One probe pass: `fetches` trilinear 3D fetches in a median of `ms` GPU milliseconds.
struct FetchProbeVariant {
  uint64_t fetches = 0;
  double ms = 0;
  double per_second() const { return ms > 0 ? double(fetches) / (ms * 1e-3) : 0.0; }
};

// The device's limit is the fastest variant: the cloud pass reads level 0 of the base volume,
// but its light cone mostly coarser levels and the detail volume is small, so cache-resident
// fetches bound what it can reach.
struct FetchProbeResult {
  FetchProbeVariant coherent;  // level 0: straight walks side by side, as the cloud march reads
  FetchProbeVariant cached;    // the same walks on level 2 (32^3): cache-resident
  FetchProbeVariant random;    // level 0 at hashed positions: the texture cache rarely helps
  std::string volume;          // what was sampled, e.g. "128x128x128 rgba8, linear, repeat"
  double limit() const;        // fetches/s of the fastest 3D variant
  // Bilinear 2D fetches along the same walks (fetch_probe_2d.comp, level 0 of a texture like
  // the weather and curl maps): the price of the cloud pass's 2D fetches.
  FetchProbeVariant plane;
  std::string plane_texture;  // e.g. "256x256 rgba8, linear, repeat"
};

// One bench cell timed a second time with every counted fetch taken twice
// (FrameSettings.fetch_twice), and the cloud time of the same round taken once: both 0 where
// it was not measured.
struct FetchPricing {
  double once_ms = 0;
  double twice_ms = 0;
};

// The cloud pass of one bench cell, against the probe's limit.
struct FetchRate {
  uint64_t fetches_3d = 0;  // timing/fetch_counts.h
  uint64_t fetches_2d = 0;
  double cloud_ms = 0;    // median GPU time of the cloud passes (the trace and the light volume)
  double per_second = 0;  // fetches_3d / cloud time
  double fraction = 0;    // per_second / probe.limit()
  // The share of the cloud time the counted fetches would take at the probes' rates,
  // (fetches_3d / limit + fetches_2d / plane rate) / cloud time: 1 would be a pass that does
  // nothing but fetch.
  double fetch_time_share = 0;
  FetchPricing pricing;
  // (twice_ms - once_ms) / once_ms: the part of the cloud time its fetches take where they
  // stand, at their own coherence and with their lanes' divergence. 0 where not measured or
  // where the second fetches added less than k_min_in_place_share: that is the noise of a
  // timing, and would make the ceiling soar.
  double in_place_share = 0;
  // fraction / in_place_share: the fraction a pass would reach that did nothing but these
  // fetches at their in-place cost (no arithmetic, no bookkeeping). The fraction exceeds it
  // only if the extra time exceeds the whole cloud time (in_place_share > 1). 0 where
  // in_place_share is.
  double fetch_bound_ceiling = 0;
};
inline constexpr double k_min_in_place_share = 0.05;
FetchRate fetch_rate(const gpu::CloudCounters& counters, double cloud_ms,
                     const FetchProbeResult& probe, FetchPricing pricing = {});

// Median GPU time over the frames of the passes whose name starts with one of `prefixes` (summed
// per frame, when several do); 0 when none does.
double pass_median_ms(const ProfileResult& profile, const std::vector<std::string>& prefixes);

struct FetchRateTable {
  std::vector<std::string> configurations;
  std::vector<std::string> views;
  std::vector<std::vector<FetchRate>> cells;  // [configuration][view]
  std::string unpriced;  // why no cell was priced, when none was for a reason: one sentence
};

// "## Fetch rate" of bench.md: the probes' rates, then per cell the cloud passes' fetches,
// time, rate, fraction of the probe and fetch-time share; then, for the cells measured with
// their fetches twice, the in-place share and the fetch-bound ceiling.
std::string fetch_rate_markdown(const FetchProbeResult& probe, const FetchRateTable& table);
// Grouped bars of the fraction (percent of the probe), one group per configuration, with the
// 50% line the speed goal names; an outline over a bar marks its fetch-bound ceiling.
std::string fetch_fraction_svg(const FetchRateTable& table);

// "## Memory by resolution" of bench.md and memory.csv: one row per resolution.
std::string memory_markdown(const std::vector<std::pair<uint32_t, uint32_t>>& resolutions,
                            const std::vector<MemoryFigures>& memory);
std::string memory_csv(const std::vector<std::pair<uint32_t, uint32_t>>& resolutions,
                       const std::vector<MemoryFigures>& memory);

}  // namespace nimbus
