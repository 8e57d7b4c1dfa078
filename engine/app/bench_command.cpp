// nimbus bench: the thesis's experiment (8.4). Three views x the optimisation configurations,
// each the median GPU frame time of N frames after warm-up, with speed-ups against "no
// optimisation" measured in the same run; the work counted per frame; the cost of each pass at
// several resolutions and the memory of the frame's graph at each; the device's own 3D fetch rate
// (the fetch probe) and the cloud pass's achieved fetch rate as a fraction of it. Writes
// bench.md, bench.csv, memory.csv, speedups.svg and fetch_fraction.svg.
#include <cstdio>
#include <ctime>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

#include "app/commands.h"
#include "app/fetch_probe.h"
#include "app/progress.h"
#include "io/atomic_file.h"
#include "passes/cloud_trace_pass.h"
#include "passes/light_volume_pass.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"
#include "timing/bench_report.h"
#include "timing/capture_files.h"
#include "vk/context.h"

namespace nimbus {
namespace {

struct Config {
  std::string name;
  uint32_t flags;  // NIMBUS_OPT_* of the optimisations switched on; the others are off
};

// Generated from the switch table (NIMBUS_SWITCHES): no optimisation, each of the thesis's
// optimisations alone in its order, all but temporal reprojection, all.
const std::vector<Config>& configs() {
  static const std::vector<Config> list = [] {
    std::vector<Config> out = {{"no optimisation", 0}};
    uint32_t all = 0;
    for (const SceneSwitch& s : scene_switches())
      if (*s.bench) {
        out.push_back({s.bench, s.flag});
        all |= s.flag;
      }
    out.push_back({"all but reprojection", all & ~NIMBUS_OPT_TEMPORAL});
    out.push_back({"all", all});
    return out;
  }();
  return list;
}

const char* const k_views[3] = {"bench-horizon", "bench-40", "bench-90"};
const char* const k_view_titles[3] = {"horizon", "40° up", "90° up (zenith)"};

// A benchmark view with the --set overrides, then the configuration's switches.
Scene configured(const char* view, const Config& config, const std::vector<std::string>& sets) {
  Scene s = embedded_scene(view);
  apply_overrides(s, sets);
  for (const SceneSwitch& sw : scene_switches())
    if (*sw.bench) sw.field(s) = (config.flags & sw.flag) != 0;
  s.god_rays.enabled = false;  // not part of the thesis's measurement
  return s;
}

// The keys the matrix sets itself cannot be --set; everything else is checked as in a scene.
void check_overrides(const std::vector<std::string>& sets) {
  for (const std::string& item : sets) {
    const std::string key = item.substr(0, item.find('='));
    bool fixed = key == "god_rays.enabled";
    for (const SceneSwitch& sw : scene_switches()) fixed = fixed || (*sw.bench && key == sw.key);
    if (fixed)
      throw InputError("--set: key '" + key +
                       "' is set by every benchmark configuration; it cannot be overridden");
  }
  try {
    check_scene_files(configured(k_views[0], configs()[0], sets));
  } catch (const SceneError& e) {
    throw InputError(e.what());
  }
}

struct Cell {
  double ms = 0;
  double cloud_ms = 0;  // the cloud passes (the trace and the light volume), same frames
  gpu::CloudCounters counters{};
  // The round whose cloud times, once and with every fetch twice, add up least.
  FetchPricing pricing;
};

// The cloud passes: the ones that add to the work counters, whose time the fetches divide.
const std::vector<std::string> k_cloud_passes = {k_cloud_trace_pass, k_light_volume_pass};

// The configurations whose fetches are also priced in place (FrameSettings.fetch_twice): "no
// optimisation", the pass that is mostly fetches, and "all", the one the speed goal names.
// Not with lightning (a --set): the flashes' lookups would be taken twice too, and they are
// not counted.
bool priced(size_t config, bool lightning) {
  return !lightning && (config == 0 || config + 1 == configs().size());
}

std::vector<std::pair<uint32_t, uint32_t>> parse_resolutions(const std::string& text) {
  std::vector<std::pair<uint32_t, uint32_t>> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    unsigned w = 0, h = 0;
    char x = 0;
    std::stringstream parse(item);
    if (!(parse >> w >> x >> h) || x != 'x' || w == 0 || h == 0 || w > 16384 || h > 16384 ||
        !parse.eof())
      throw InputError("--resolutions: '" + item + "' is not WIDTHxHEIGHT (1 to 16384)");
    out.emplace_back(w, h);
  }
  if (out.empty()) throw InputError("--resolutions is empty");
  return out;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Grouped bars of the speed-ups, one group per configuration, one bar per view.
std::string speedup_chart(const std::vector<std::array<Cell, 3>>& table) {
  const int width = 900, height = 420, left = 60, bottom = 150, top = 30;
  double max_speedup = 1;
  for (const auto& row : table)
    for (int v = 0; v < 3; ++v) max_speedup = std::max(max_speedup, table[0][v].ms / row[v].ms);
  const double scale = (height - bottom - top) / max_speedup;
  const char* colors[3] = {"#4e79a7", "#f28e2b", "#59a14f"};
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\">Speed-up over no optimisation "
      << "(higher is better)</text>\n";
  const double group = double(width - left - 20) / table.size();
  const double baseline = height - bottom;
  for (double tick = 1; tick <= max_speedup; tick *= 2) {
    double y = baseline - tick * scale;
    svg << "<line x1=\"" << left << "\" x2=\"" << width - 20 << "\" y1=\"" << y << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 8 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\">" << tick << "x</text>\n";
  }
  for (size_t c = 0; c < table.size(); ++c) {
    double x0 = left + c * group + group * 0.15;
    double bar = group * 0.7 / 3;
    for (int v = 0; v < 3; ++v) {
      double s = table[0][v].ms / table[c][v].ms;
      svg << "<rect x=\"" << x0 + v * bar << "\" y=\"" << baseline - s * scale << "\" width=\""
          << bar - 1 << "\" height=\"" << s * scale << "\" fill=\"" << colors[v] << "\"><title>"
          << configs()[c].name << ", " << k_view_titles[v] << ": " << fmt("%.2f", s)
          << "x</title></rect>\n";
    }
    svg << "<text transform=\"translate(" << x0 + group * 0.35 << "," << baseline + 12
        << ") rotate(40)\">" << configs()[c].name << "</text>\n";
  }
  for (int v = 0; v < 3; ++v)
    svg << "<rect x=\"" << width - 200 << "\" y=\"" << 30 + 18 * v
        << "\" width=\"12\" height=\"12\" fill=\"" << colors[v] << "\"/><text x=\"" << width - 182
        << "\" y=\"" << 40 + 18 * v << "\">" << k_view_titles[v] << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

}  // namespace

int run_bench(const BenchOptions& options) {
  std::vector<std::pair<uint32_t, uint32_t>> resolutions = parse_resolutions(options.resolutions);
  check_overrides(options.sets);
  check_output_file((std::filesystem::path(options.out_dir) / "bench.md").string());
  Context context({.validation = options.gpu.validation, .device_name = options.gpu.device});
  Renderer renderer(context);
  // Every cell's frame and every resolution's, before the first is measured.
  for (const Config& config : configs())
    for (const char* view : k_views)
      check_frame_limits(renderer,
                         {.frame = {.scene = configured(view, config, options.sets),
                                    .width = options.width,
                                    .height = options.height}},
                         size_flags(options.width, options.height));
  for (auto [w, h] : resolutions)
    check_frame_limits(renderer,
                       {.frame = {.scene = configured("bench-40", configs().back(), options.sets),
                                  .width = w,
                                  .height = h}},
                       "--resolutions " + std::to_string(w) + "x" + std::to_string(h));
  Progress progress("measurement");
  const bool lightning = configured(k_views[0], configs()[0], options.sets).lightning.enabled;
  const char* const k_unpriced =
      "lightning is on, and the flashes' lookups would be taken twice too, uncounted.";
  if (lightning)
    std::fprintf(stderr, "note: the fetches are not priced in place: %s\n", k_unpriced);
  size_t cells_per_round = 0;
  for (size_t c = 0; c < configs().size(); ++c) cells_per_round += priced(c, lightning) ? 6 : 3;
  const uint32_t total =
      static_cast<uint32_t>(cells_per_round * options.rounds + resolutions.size() + 1);
  uint32_t done = 0;

  std::vector<std::array<Cell, 3>> table(configs().size());
  std::string device, driver;
  // Rounds go through the whole matrix in turn, so a slow spell of the machine hits one
  // round's cells, not one configuration; each cell keeps its fastest median.
  for (uint32_t round = 0; round < options.rounds; ++round)
    for (size_t c = 0; c < configs().size(); ++c)
      for (int v = 0; v < 3; ++v) {
        const FrameSettings frame{.scene = configured(k_views[v], configs()[c], options.sets),
                                  .width = options.width,
                                  .height = options.height};
        ProfileResult r =
            renderer.profile({.frame = frame, .frames = options.frames}, options.warmup);
        std::vector<double> ms;
        for (const FrameTiming& f : r.frames) ms.push_back(f.gpu_ms);
        double cell_ms = median(ms);
        Cell& cell = table[c][v];
        const double once_ms = pass_median_ms(r, k_cloud_passes);
        if (round == 0 || cell_ms < cell.ms) {
          cell.ms = cell_ms;
          cell.cloud_ms = once_ms;
          cell.counters = r.counters;
        }
        device = r.device;
        driver = r.driver;
        progress(++done, total);
        // Right after the cell itself, so that both see the machine alike. The pair kept is the
        // round whose two times add up least: choosing by either time alone would favour a
        // share that is too small (the fastest doubled run) or too large (the fastest single).
        if (priced(c, lightning)) {
          FrameSettings twice = frame;
          twice.fetch_twice = true;
          const double twice_ms = pass_median_ms(
              renderer.profile({.frame = twice, .frames = options.frames}, options.warmup),
              k_cloud_passes);
          if (round == 0 || once_ms + twice_ms < cell.pricing.once_ms + cell.pricing.twice_ms)
            cell.pricing = {once_ms, twice_ms};
          progress(++done, total);
        }
      }

  // Cost of each pass by resolution, all optimisations on, the 40-degree view.
  std::vector<ProfileResult> by_resolution;
  for (auto [w, h] : resolutions) {
    by_resolution.push_back(
        renderer.profile({.frame = {.scene = configured("bench-40", configs().back(), options.sets),
                                    .width = w,
                                    .height = h},
                          .frames = options.frames},
                         options.warmup));
    progress(++done, total);
  }

  // The device's own fetch rate, after the matrix: the store holds the noise by now.
  const FetchProbeResult probe = measure_fetch_rate(renderer, options.frames, options.warmup);
  progress(++done, total);
  FetchRateTable fetches;
  for (const Config& c : configs()) fetches.configurations.push_back(c.name);
  for (const char* t : k_view_titles) fetches.views.push_back(t);
  if (lightning) fetches.unpriced = k_unpriced;
  for (const auto& row : table) {
    fetches.cells.emplace_back();
    for (const Cell& cell : row)
      fetches.cells.back().push_back(fetch_rate(cell.counters, cell.cloud_ms, probe, cell.pricing));
  }

  char date[32];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  std::ostringstream md, csv;
  csv << std::setprecision(12);  // the in-place share is a difference of two of these times
  md << "# Nimbus benchmark\n\n"
     << "Device: " << device << " (" << driver << "). Date: " << date << ". Resolution "
     << options.width << "x" << options.height << "; each cell is the median GPU time of "
     << options.frames << " frames after " << options.warmup << " warm-up, the fastest of "
     << options.rounds
     << " interleaved rounds; speed-up (x) against \"no optimisation\" in the same run. God rays "
        "off, as in the thesis.\n\n";
  md << "| configuration |";
  for (const char* t : k_view_titles) md << " " << t << " ms | FPS | x |";
  md << "\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  csv << "configuration,view,gpu_ms,fps,speedup,rays,steps,density_samples,cheap_samples,"
         "light_samples,volume_samples,cloud_ms,fetches_3d,fetches_2d,fetches_3d_per_s,"
         "probe_3d_per_s,probe_coherent_3d_per_s,probe_cached_3d_per_s,probe_random_3d_per_s,"
         "fraction_of_probe,probe_2d_per_s,fetch_time_share,cloud_ms_priced_once,"
         "cloud_ms_fetches_twice,in_place_fetch_share,fetch_bound_ceiling\n";
  for (size_t c = 0; c < table.size(); ++c) {
    md << "| " << configs()[c].name << " |";
    for (int v = 0; v < 3; ++v) {
      const Cell& cell = table[c][v];
      double speedup = table[0][v].ms / cell.ms;
      md << " " << fmt("%.2f", cell.ms) << " | " << fmt("%.1f", 1000.0 / cell.ms) << " | "
         << fmt("%.2f", speedup) << " |";
      csv << '"' << configs()[c].name << "\"," << k_views[v] << "," << cell.ms << ","
          << 1000.0 / cell.ms << "," << speedup << "," << cell.counters.rays << ","
          << cell.counters.steps << "," << cell.counters.density_samples << ","
          << cell.counters.cheap_samples << "," << cell.counters.light_samples << ","
          << cell.counters.volume_samples;
      const FetchRate& f = fetches.cells[c][v];
      csv << "," << cell.cloud_ms << "," << f.fetches_3d << "," << f.fetches_2d << ","
          << f.per_second << "," << probe.limit() << "," << probe.coherent.per_second() << ","
          << probe.cached.per_second() << "," << probe.random.per_second() << "," << f.fraction
          << "," << probe.plane.per_second() << "," << f.fetch_time_share << ","
          << f.pricing.once_ms << "," << f.pricing.twice_ms << "," << f.in_place_share << ","
          << f.fetch_bound_ceiling << "\n";
    }
    md << "\n";
  }
  md << "\n![speed-ups](speedups.svg)\n\n## Work per frame, counted by the cloud passes\n\n"
     << "| configuration | view | rays | steps | density samples | cheap samples | light samples "
        "| light-volume reads |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (size_t c = 0; c < table.size(); ++c)
    for (int v = 0; v < 3; ++v) {
      const auto& k = table[c][v].counters;
      md << "| " << configs()[c].name << " | " << k_view_titles[v] << " | " << k.rays << " | "
         << k.steps << " | " << k.density_samples << " | " << k.cheap_samples << " | "
         << k.light_samples << " | " << k.volume_samples << " |\n";
    }
  md << "\n## Cost of each pass by resolution (all optimisations, 40° view)\n\n| pass |";
  for (auto [w, h] : resolutions) md << " " << w << "x" << h << " ms |";
  md << "\n|---|";
  for (size_t i = 0; i < resolutions.size(); ++i) md << "---:|";
  md << "\n";
  std::vector<std::vector<PassSummary>> summaries;
  for (const ProfileResult& r : by_resolution) summaries.push_back(summarize(r));
  for (size_t p = 0; p < summaries.front().size(); ++p) {
    md << "| " << summaries.front()[p].name << " |";
    for (const auto& s : summaries)
      md << " " << (p < s.size() ? fmt("%.3f", s[p].median_ms) : "") << " |";
    md << "\n";
  }
  md << "| transient memory, aliased |";
  for (const ProfileResult& r : by_resolution)
    md << " " << fmt("%.2f", r.memory.transient / 1048576.0) << " MiB |";
  md << "\n| transient memory, not aliased |";
  for (const ProfileResult& r : by_resolution)
    md << " " << fmt("%.2f", r.memory.transient_unaliased / 1048576.0) << " MiB |";
  md << "\n";
  std::vector<MemoryFigures> memory;
  for (const ProfileResult& r : by_resolution) memory.push_back(r.memory);
  md << "\n" << memory_markdown(resolutions, memory) << "\n" << fetch_rate_markdown(probe, fetches);

  const std::filesystem::path dir = options.out_dir;
  write_text(dir / "bench.md", md.str());
  write_text(dir / "bench.csv", csv.str());
  write_text(dir / "memory.csv", memory_csv(resolutions, memory));
  write_text(dir / "speedups.svg", speedup_chart(table));
  write_text(dir / "fetch_fraction.svg", fetch_fraction_svg(fetches));
  std::printf("%s", md.str().c_str());
  std::fprintf(stderr,
               "wrote bench.md, bench.csv, memory.csv, speedups.svg, fetch_fraction.svg to %s\n",
               options.out_dir.c_str());
  return exit_status(context);
}

}  // namespace nimbus
