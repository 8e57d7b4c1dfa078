// What a timing capture becomes: a per-pass table for the terminal, CSV (one row per pass per
// frame) and a Chrome trace-event JSON file (Perfetto UI / chrome://tracing: a GPU-queue track
// and a CPU track, each pass a complete event named after it, with its frame number).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "timing/profile_result.h"

namespace nimbus {

struct PassSummary {
  std::string name;
  double median_ms = 0, min_ms = 0, max_ms = 0, share = 0;  // GPU; share of the frame, 0..1
  double cpu_median_ms = 0;
};

// Per pass in execution order, over the captured frames; the last row is the whole frame.
std::vector<PassSummary> summarize(const ProfileResult& profile);
double median(std::vector<double> values);

std::string pass_table(const ProfileResult& profile);
void write_timing_csv(const std::filesystem::path& path, const ProfileResult& profile);
// `settings` go into the trace's metadata (scene, resolution, switches).
void write_chrome_trace(const std::filesystem::path& path, const ProfileResult& profile,
                        const std::string& settings);

}  // namespace nimbus
