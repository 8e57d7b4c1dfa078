// Runs the fetch-rate probe (passes/fetch_probe_pass.h) on a renderer's frame runner, against
// the base noise volume its persistent store holds (baked first if it does not).
#pragma once

#include <cstdint>

#include "renderer/renderer.h"
#include "timing/bench_report.h"

namespace nimbus {

// The probe's variants (three 3D, one 2D), each the median GPU time of `frames` frames after
// `warmup` (at least one, so that no bake lands in a measured frame). The dispatch grows (up to
// 64x) until a variant takes a few milliseconds, so a fast GPU's rate is not lost in timer noise.
FetchProbeResult measure_fetch_rate(Renderer& renderer, uint32_t frames, uint32_t warmup);

}  // namespace nimbus
