#include "timing/bench_report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "timing/capture_files.h"
#include "timing/fetch_counts.h"

namespace nimbus {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string mib(VkDeviceSize bytes) {
  return fmt("%.2f", double(bytes) / 1048576.0);
}

// Fetches per second with an SI prefix: "1.23 G".
std::string rate(double per_second) {
  const char* prefixes[] = {"", "k", "M", "G", "T"};
  int i = 0;
  while (per_second >= 1000.0 && i < 4) {
    per_second /= 1000.0;
    ++i;
  }
  return fmt("%.3g", per_second) + " " + prefixes[i];
}

}  // namespace

double FetchProbeResult::limit() const {
  return std::max({coherent.per_second(), cached.per_second(), random.per_second()});
}

FetchRate fetch_rate(const gpu::CloudCounters& counters, double cloud_ms,
                     const FetchProbeResult& probe, FetchPricing pricing) {
  FetchRate r;
  r.fetches_3d = cloud_fetches_3d(counters);
  r.fetches_2d = cloud_fetches_2d(counters);
  r.cloud_ms = cloud_ms;
  r.per_second = cloud_ms > 0 ? double(r.fetches_3d) / (cloud_ms * 1e-3) : 0.0;
  const double limit = probe.limit();
  r.fraction = limit > 0 ? r.per_second / limit : 0.0;
  const double plane = probe.plane.per_second();
  if (cloud_ms > 0 && limit > 0 && plane > 0)
    r.fetch_time_share =
        (double(r.fetches_3d) / limit + double(r.fetches_2d) / plane) / (cloud_ms * 1e-3);
  r.pricing = pricing;
  if (pricing.once_ms > 0 && pricing.twice_ms >= pricing.once_ms * (1 + k_min_in_place_share)) {
    r.in_place_share = (pricing.twice_ms - pricing.once_ms) / pricing.once_ms;
    r.fetch_bound_ceiling = r.fraction / r.in_place_share;
  }
  return r;
}

double pass_median_ms(const ProfileResult& profile, const std::vector<std::string>& prefixes) {
  std::vector<double> per_frame;
  for (const FrameTiming& f : profile.frames) {
    double sum = 0;
    bool found = false;
    for (const PassTiming& p : f.passes)
      if (std::any_of(prefixes.begin(), prefixes.end(),
                      [&](const std::string& prefix) { return p.name.rfind(prefix, 0) == 0; })) {
        sum += p.gpu_ms;
        found = true;
      }
    if (found) per_frame.push_back(sum);
  }
  return median(per_frame);
}

std::string fetch_rate_markdown(const FetchProbeResult& probe, const FetchRateTable& table) {
  std::ostringstream md;
  md << "## Fetch rate\n\n"
     << "The device's own trilinear 3D-fetch rate, measured by the fetch probe (" << probe.volume
     << ", mip 0, "
     << "each pass the median GPU time of the measured frames):\n\n"
     << "| probe | fetches | ms | fetches/s |\n|---|---:|---:|---:|\n"
     << "| coherent walks, level 0 (as the march's rays) | " << probe.coherent.fetches << " | "
     << fmt("%.3f", probe.coherent.ms) << " | " << rate(probe.coherent.per_second()) << " |\n"
     << "| coherent walks, level 2 (cache-resident) | " << probe.cached.fetches << " | "
     << fmt("%.3f", probe.cached.ms) << " | " << rate(probe.cached.per_second()) << " |\n"
     << "| random positions, level 0 | " << probe.random.fetches << " | "
     << fmt("%.3f", probe.random.ms) << " | " << rate(probe.random.per_second()) << " |\n"
     << "| 2D: coherent walks, level 0 (" << probe.plane_texture << ") | " << probe.plane.fetches
     << " | " << fmt("%.3f", probe.plane.ms) << " | " << rate(probe.plane.per_second()) << " |\n\n"
     << "The device's limit is the fastest 3D variant, " << rate(probe.limit())
     << "fetches/s: the cloud pass reads level 0 of the base volume for its march, but its "
        "light cone reads levels 0 to 3 and the detail volume is 32^3, so much of what it "
        "fetches is cache-resident.\n\n"
     << "The cloud passes' 3D fetches (the trace's and the light volume's: 2 per full density "
        "sample, 1 per cheap sample, 1 per light-volume read; `engine/timing/fetch_counts.h`) "
        "per second of their GPU time, as a fraction of the device's limit. Their 2D fetches "
        "(weather map, curl) are counted beside them, not in the fraction. The fetch-time share "
        "prices both at the probes' rates: the part of the cloud time the counted fetches would "
        "take, 100% for a pass that did nothing else.\n\n"
     << "| configuration | view | cloud passes ms | 3D fetches | 2D fetches | 3D fetches/s | "
        "of the probe | fetch-time share |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (size_t c = 0; c < table.cells.size(); ++c)
    for (size_t v = 0; v < table.cells[c].size(); ++v) {
      const FetchRate& r = table.cells[c][v];
      md << "| " << table.configurations[c] << " | " << table.views[v] << " | "
         << fmt("%.2f", r.cloud_ms) << " | " << r.fetches_3d << " | " << r.fetches_2d << " | "
         << rate(r.per_second) << " | " << fmt("%.1f", 100.0 * r.fraction) << "% | "
         << fmt("%.1f", 100.0 * r.fetch_time_share) << "% |\n";
    }
  md << "\n![fetch-rate fraction](fetch_fraction.svg)\n";
  bool priced = false;
  for (const auto& row : table.cells)
    for (const FetchRate& r : row) priced = priced || r.pricing.twice_ms > 0;
  if (!table.unpriced.empty())
    md << "\nThe fetches were not priced in place: " << table.unpriced << "\n";
  if (!priced) return md.str();
  md << "\n### What the fetches cost in place\n\n"
     << "These cells were measured a second time in every round, right after the cell, with "
        "every counted fetch taken twice (`FrameSettings.fetch_twice`; the picture and the "
        "counters stay the same): the extra time is what the fetches cost in the pass, at its "
        "own coherence and with its lanes' divergence. Each row is the round whose two times "
        "add up least, so that a slow spell on either side is not kept. The in-place share is "
        "the extra over the cloud time once. The fetch-bound ceiling, the fraction over the "
        "in-place share, is the fraction of a pass that did nothing but these fetches, at what "
        "they cost here: no arithmetic and no bookkeeping. A fraction can approach its ceiling, "
        "and passes it only if the extra time exceeded "
        "the whole cloud time. An extra under "
     << fmt("%.0f", 100.0 * k_min_in_place_share)
     << "% is within a timing's noise and prices nothing.\n\n"
     << "| configuration | view | once ms | fetches twice ms | in-place share | of the probe | "
        "fetch-bound ceiling |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (size_t c = 0; c < table.cells.size(); ++c)
    for (size_t v = 0; v < table.cells[c].size(); ++v) {
      const FetchRate& r = table.cells[c][v];
      if (r.pricing.twice_ms <= 0) continue;
      const bool measured = r.in_place_share > 0;
      md << "| " << table.configurations[c] << " | " << table.views[v] << " | "
         << fmt("%.2f", r.pricing.once_ms) << " | " << fmt("%.2f", r.pricing.twice_ms) << " | "
         << (measured ? fmt("%.1f", 100.0 * r.in_place_share) + "%"
                      : fmt("under %.0f%%", 100.0 * k_min_in_place_share))
         << " | " << fmt("%.1f", 100.0 * r.fraction) << "% | "
         << (measured ? fmt("%.1f", 100.0 * r.fetch_bound_ceiling) + "%" : "-") << " |\n";
    }
  return md.str();
}

std::string fetch_fraction_svg(const FetchRateTable& table) {
  const int width = 900, height = 420, left = 60, bottom = 150, top = 30;
  double max_percent = 100;
  for (const auto& row : table.cells)
    for (const FetchRate& r : row)
      max_percent = std::max({max_percent, 100.0 * r.fraction, 100.0 * r.fetch_bound_ceiling});
  const double scale = (height - bottom - top) / max_percent;
  const char* colors[3] = {"#4e79a7", "#f28e2b", "#59a14f"};
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\">Cloud pass 3D fetch rate, % of "
      << "the device's probe rate (dashed: 50%; outline: the fetch-bound ceiling)</text>\n";
  const double baseline = height - bottom;
  for (double tick = 0; tick <= max_percent + 1e-9; tick += 25) {
    const double y = baseline - tick * scale;
    svg << "<line x1=\"" << left << "\" x2=\"" << width - 20 << "\" y1=\"" << y << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 8 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\">" << tick << "%</text>\n";
  }
  const double y50 = baseline - 50 * scale;
  svg << "<line x1=\"" << left << "\" x2=\"" << width - 20 << "\" y1=\"" << y50 << "\" y2=\"" << y50
      << "\" stroke=\"#c33\" stroke-dasharray=\"6,4\"/>\n";
  const size_t groups = std::max<size_t>(table.cells.size(), 1);
  const double group = double(width - left - 20) / groups;
  for (size_t c = 0; c < table.cells.size(); ++c) {
    const double x0 = left + c * group + group * 0.15;
    const double bar = group * 0.7 / std::max<size_t>(table.cells[c].size(), 1);
    for (size_t v = 0; v < table.cells[c].size(); ++v) {
      const double percent = 100.0 * table.cells[c][v].fraction;
      svg << "<rect x=\"" << x0 + v * bar << "\" y=\"" << baseline - percent * scale
          << "\" width=\"" << bar - 1 << "\" height=\"" << percent * scale << "\" fill=\""
          << colors[v % 3] << "\"><title>" << table.configurations[c] << ", " << table.views[v]
          << ": " << fmt("%.1f", percent) << "%</title></rect>\n";
      const double ceiling = 100.0 * table.cells[c][v].fetch_bound_ceiling;
      if (ceiling > 0)
        svg << "<rect x=\"" << x0 + v * bar << "\" y=\"" << baseline - ceiling * scale
            << "\" width=\"" << bar - 1 << "\" height=\"" << ceiling * scale
            << "\" fill=\"none\" stroke=\"" << colors[v % 3] << "\" stroke-width=\"1.5\"><title>"
            << table.configurations[c] << ", " << table.views[v] << ": fetch-bound ceiling "
            << fmt("%.1f", ceiling) << "%</title></rect>\n";
    }
    svg << "<text transform=\"translate(" << x0 + group * 0.35 << "," << baseline + 12
        << ") rotate(40)\">" << table.configurations[c] << "</text>\n";
  }
  for (size_t v = 0; v < table.views.size(); ++v)
    svg << "<rect x=\"" << width - 200 << "\" y=\"" << 30 + 18 * v
        << "\" width=\"12\" height=\"12\" fill=\"" << colors[v % 3] << "\"/><text x=\""
        << width - 182 << "\" y=\"" << 40 + 18 * v << "\">" << table.views[v] << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

std::string memory_markdown(const std::vector<std::pair<uint32_t, uint32_t>>& resolutions,
                            const std::vector<MemoryFigures>& memory) {
  std::ostringstream md;
  md << "## Memory by resolution (all optimisations, 40° view)\n\n"
     << "Device memory of the frame's graph, MiB. Transient: images and buffers that live "
        "within a frame (aliased: disjoint lifetimes share memory, as the renderer runs; not "
        "aliased: each its own). History: both images of each reprojection history. "
        "Persistent: the noise volumes and the weather map, kept across frames. Host: staging "
        "and readback buffers. Total: with aliasing.\n\n"
     << "| resolution | transient, aliased | transient, not aliased | history | persistent | "
        "host (staging, readback) | total |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (size_t i = 0; i < resolutions.size() && i < memory.size(); ++i) {
    const MemoryFigures& m = memory[i];
    md << "| " << resolutions[i].first << "x" << resolutions[i].second << " | " << mib(m.transient)
       << " | " << mib(m.transient_unaliased) << " | " << mib(m.history) << " | "
       << mib(m.persistent) << " | " << mib(m.host) << " | " << mib(m.total()) << " |\n";
  }
  return md.str();
}

std::string memory_csv(const std::vector<std::pair<uint32_t, uint32_t>>& resolutions,
                       const std::vector<MemoryFigures>& memory) {
  std::ostringstream csv;
  csv << "width,height,transient_bytes,transient_unaliased_bytes,history_bytes,persistent_bytes,"
         "host_bytes,total_bytes\n";
  for (size_t i = 0; i < resolutions.size() && i < memory.size(); ++i) {
    const MemoryFigures& m = memory[i];
    csv << resolutions[i].first << "," << resolutions[i].second << "," << m.transient << ","
        << m.transient_unaliased << "," << m.history << "," << m.persistent << "," << m.host << ","
        << m.total() << "\n";
  }
  return csv.str();
}

}  // namespace nimbus
