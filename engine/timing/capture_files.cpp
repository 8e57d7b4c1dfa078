#include "timing/capture_files.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.h"

namespace nimbus {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<PassSummary> summarize(const ProfileResult& profile) {
  std::vector<PassSummary> rows;
  if (profile.frames.empty()) return rows;
  const size_t passes = profile.frames.front().passes.size();
  std::vector<double> frame_ms;
  for (const FrameTiming& f : profile.frames) frame_ms.push_back(f.gpu_ms);
  const double frame_median = median(frame_ms);
  for (size_t p = 0; p < passes; ++p) {
    std::vector<double> gpu, cpu;
    for (const FrameTiming& f : profile.frames) {
      if (p >= f.passes.size()) continue;
      gpu.push_back(f.passes[p].gpu_ms);
      cpu.push_back(f.passes[p].cpu_record_ms);
    }
    PassSummary s;
    s.name = profile.frames.front().passes[p].name;
    s.median_ms = median(gpu);
    s.min_ms = *std::min_element(gpu.begin(), gpu.end());
    s.max_ms = *std::max_element(gpu.begin(), gpu.end());
    s.share = frame_median > 0 ? s.median_ms / frame_median : 0;
    s.cpu_median_ms = median(cpu);
    rows.push_back(s);
  }
  PassSummary total{"frame",
                    frame_median,
                    *std::min_element(frame_ms.begin(), frame_ms.end()),
                    *std::max_element(frame_ms.begin(), frame_ms.end()),
                    1.0,
                    0};
  std::vector<double> cpu;
  for (const FrameTiming& f : profile.frames) cpu.push_back(f.cpu_record_ms);
  total.cpu_median_ms = median(cpu);
  rows.push_back(total);
  return rows;
}

std::string pass_table(const ProfileResult& profile) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-28s %10s %10s %10s %7s %10s\n", "pass", "median ms", "min ms",
                "max ms", "share", "cpu ms");
  out << line;
  for (const PassSummary& s : summarize(profile)) {
    std::snprintf(line, sizeof line, "%-28s %10.3f %10.3f %10.3f %6.1f%% %10.3f\n", s.name.c_str(),
                  s.median_ms, s.min_ms, s.max_ms, 100.0 * s.share, s.cpu_median_ms);
    out << line;
  }
  std::snprintf(line, sizeof line, "%-28s %10.3f\n", "wall (submit to fence)",
                median(profile.wall_ms));
  out << line;
  return out.str();
}

void write_timing_csv(const std::filesystem::path& path, const ProfileResult& profile) {
  std::ostringstream out;
  out << "frame,pass,gpu_begin_ms,gpu_ms,cpu_record_ms\n";
  for (const FrameTiming& f : profile.frames)
    for (const PassTiming& p : f.passes)
      out << f.frame << ",\"" << p.name << "\"," << p.gpu_begin_ms << "," << p.gpu_ms << ","
          << p.cpu_record_ms << "\n";
  std::string text = out.str();
  write_file_atomically(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

void write_chrome_trace(const std::filesystem::path& path, const ProfileResult& profile,
                        const std::string& settings) {
  // Trace-event format: "X" complete events with ts and dur in microseconds, "M" metadata
  // events naming the process and its two threads.
  nlohmann::json events = nlohmann::json::array();
  auto name_thread = [&](int tid, const char* name) {
    events.push_back({{"name", "thread_name"},
                      {"ph", "M"},
                      {"pid", 1},
                      {"tid", tid},
                      {"args", {{"name", name}}}});
  };
  events.push_back({{"name", "process_name"},
                    {"ph", "M"},
                    {"pid", 1},
                    {"tid", 1},
                    {"args", {{"name", "nimbus (" + profile.device + ")"}}}});
  name_thread(1, "GPU queue");
  name_thread(2, "CPU recording");
  for (const FrameTiming& f : profile.frames) {
    // GPU passes on the host time axis, starting at the frame's submission.
    for (const PassTiming& p : f.passes)
      events.push_back({{"name", p.name},
                        {"cat", "gpu"},
                        {"ph", "X"},
                        {"pid", 1},
                        {"tid", 1},
                        {"ts", (f.submit_host_ms + p.gpu_begin_ms) * 1000.0},
                        {"dur", p.gpu_ms * 1000.0},
                        {"args", {{"frame", f.frame}}}});
    // CPU recording happened just before submission; lay the passes out back to back.
    double t = f.submit_host_ms - f.cpu_record_ms;
    for (const PassTiming& p : f.passes) {
      events.push_back({{"name", p.name},
                        {"cat", "cpu"},
                        {"ph", "X"},
                        {"pid", 1},
                        {"tid", 2},
                        {"ts", t * 1000.0},
                        {"dur", p.cpu_record_ms * 1000.0},
                        {"args", {{"frame", f.frame}}}});
      t += p.cpu_record_ms;
    }
  }
  nlohmann::json doc = {
      {"traceEvents", events},
      {"displayTimeUnit", "ms"},
      {"otherData",
       {{"device", profile.device}, {"driver", profile.driver}, {"settings", settings}}}};
  std::string text = doc.dump(1) + "\n";
  write_file_atomically(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

}  // namespace nimbus
