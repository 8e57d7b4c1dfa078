// nimbus bench's fetch-rate probe, fetch-rate fraction and memory table, at tiny sizes (the
// benchmark itself is not a test): the probe's rate is plausible, and every fraction in the CSV
// follows from the counters and times beside it; the memory table adds up.
// bench_report_test.cpp checks the report's functions on made-up numbers, without a GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "csv_file.h"
#include "run_command.h"
#include "timing/bench_report.h"
#include "timing/fetch_counts.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

// Rows of a CSV file as column name -> cell.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  auto text = lines(path);
  std::vector<std::map<std::string, std::string>> rows;
  if (text.empty()) return rows;
  const std::vector<std::string> header = split_csv(text[0]);
  for (size_t i = 1; i < text.size(); ++i) {
    std::vector<std::string> cells = split_csv(text[i]);
    EXPECT_EQ(cells.size(), header.size()) << text[i];
    std::map<std::string, std::string> row;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(row);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& column) {
  auto it = row.find(column);
  if (it == row.end()) {
    ADD_FAILURE() << "no column " << column;
    return NAN;
  }
  return std::stod(it->second);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(BenchFetchRate, ProbeIsPlausibleAndEveryFractionFollowsFromItsCounters) {
  const fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "bench_fetch_rate";
  fs::remove_all(dir);
  fs::create_directories(dir);
  CommandResult run = run_nimbus(
      "bench --validation --width 16 --height 9 --frames 1 --warmup 0 --rounds 1 "
      "--resolutions 16x9,32x18 --out-dir " +
      dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("## Fetch rate"), std::string::npos) << "stdout has the section";

  auto rows = read_csv(dir / "bench.csv");
  ASSERT_EQ(rows.size(), 10u * 3);  // none, 7 switches alone, all but reprojection, all
  const double probe = num(rows[0], "probe_3d_per_s");
  // A CPU driver does millions of trilinear fetches a second, a GPU up to about 1e12.
  for (const char* variant :
       {"probe_coherent_3d_per_s", "probe_cached_3d_per_s", "probe_random_3d_per_s"}) {
    SCOPED_TRACE(variant);
    EXPECT_GT(num(rows[0], variant), 1e6);
    EXPECT_LT(num(rows[0], variant), 1e12);
    EXPECT_LE(num(rows[0], variant), probe) << "the limit is the fastest variant";
  }
  EXPECT_EQ(probe, std::max({num(rows[0], "probe_coherent_3d_per_s"),
                             num(rows[0], "probe_cached_3d_per_s"),
                             num(rows[0], "probe_random_3d_per_s")}));
  for (const auto& row : rows) {
    SCOPED_TRACE(row.at("configuration") + ", " + row.at("view"));
    EXPECT_EQ(num(row, "probe_3d_per_s"), probe) << "one probe for the whole run";
    gpu::CloudCounters counters{};
    counters.steps = uint32_t(num(row, "steps"));
    counters.density_samples = uint32_t(num(row, "density_samples"));
    counters.cheap_samples = uint32_t(num(row, "cheap_samples"));
    counters.light_samples = uint32_t(num(row, "light_samples"));
    counters.volume_samples = uint32_t(num(row, "volume_samples"));
    const double fetches_3d = num(row, "fetches_3d"), fetches_2d = num(row, "fetches_2d");
    EXPECT_EQ(fetches_3d, double(cloud_fetches_3d(counters)));
    EXPECT_EQ(fetches_2d, double(cloud_fetches_2d(counters)));
    // The same sums written out: every full sample fetches base and detail, every cheap one
    // the base, every light-volume read the volume; the weather map once per step and light
    // sample, the curl once per full sample.
    EXPECT_EQ(fetches_3d,
              2.0 * counters.density_samples + counters.cheap_samples + counters.volume_samples);
    const bool light_volume =
        row.at("configuration") == "light volume" || row.at("configuration").rfind("all", 0) == 0;
    EXPECT_EQ(counters.volume_samples > 0, light_volume) << "read only with optimise.light_volume";
    EXPECT_EQ(fetches_2d,
              double(counters.density_samples) + counters.steps + counters.light_samples);
    const double cloud_ms = num(row, "cloud_ms");
    EXPECT_GT(cloud_ms, 0.0);
    EXPECT_LE(cloud_ms, num(row, "gpu_ms") * 1.0001) << "the cloud pass is part of the frame";
    const double per_s = fetches_3d / (cloud_ms * 1e-3);
    EXPECT_NEAR(num(row, "fetches_3d_per_s"), per_s, 1e-4 * per_s);
    EXPECT_NEAR(num(row, "fraction_of_probe"), per_s / probe, 1e-4 * per_s / probe);
    // The fetch-time share prices the 2D fetches at the 2D probe's rate.
    const double probe_2d = num(row, "probe_2d_per_s");
    EXPECT_GT(probe_2d, 1e6);
    EXPECT_LT(probe_2d, 1e13);
    const double share = (fetches_3d / probe + fetches_2d / probe_2d) / (cloud_ms * 1e-3);
    EXPECT_NEAR(num(row, "fetch_time_share"), share, 1e-4 * share);
    EXPECT_GT(num(row, "fetch_time_share"), num(row, "fraction_of_probe"));
    // "no optimisation" and "all" are timed again with their fetches twice; the ceiling follows
    // from the two times of the round priced and the cell's fraction.
    const std::string config = row.at("configuration");
    const double once = num(row, "cloud_ms_priced_once");
    const double twice = num(row, "cloud_ms_fetches_twice");
    EXPECT_EQ(twice > 0, config == "no optimisation" || config == "all");
    EXPECT_EQ(once > 0, twice > 0) << "the two times of one round";
    const double in_place =
        once > 0 && twice >= once * (1 + k_min_in_place_share) ? (twice - once) / once : 0.0;
    EXPECT_NEAR(num(row, "in_place_fetch_share"), in_place, 1e-4 * in_place);
    const double ceiling = in_place > 0 ? num(row, "fraction_of_probe") / in_place : 0.0;
    EXPECT_NEAR(num(row, "fetch_bound_ceiling"), ceiling, 1e-4 * ceiling);
  }

  auto memory = read_csv(dir / "memory.csv");
  ASSERT_EQ(memory.size(), 2u);
  for (const auto& m : memory) {
    EXPECT_EQ(num(m, "total_bytes"), num(m, "transient_bytes") + num(m, "history_bytes") +
                                         num(m, "persistent_bytes") + num(m, "host_bytes"));
    EXPECT_LE(num(m, "transient_bytes"), num(m, "transient_unaliased_bytes"));
    // The noise volumes alone: 128^3 and 32^3 RGBA8 with mips, and 256^2 RGBA8 (at least).
    EXPECT_GE(num(m, "persistent_bytes"), 128.0 * 128 * 128 * 4 + 32 * 32 * 32 * 4 + 256 * 256 * 4);
    EXPECT_GT(num(m, "history_bytes"), 0.0) << "temporal reprojection keeps a history";
    EXPECT_GT(num(m, "host_bytes"), 0.0) << "the frame's readback";
  }
  // Four times the pixels: the resolution-dependent memory grows, the noise does not.
  EXPECT_GT(num(memory[1], "transient_bytes"), num(memory[0], "transient_bytes"));
  EXPECT_GT(num(memory[1], "history_bytes"), num(memory[0], "history_bytes"));
  EXPECT_EQ(num(memory[1], "persistent_bytes"), num(memory[0], "persistent_bytes"));

  const std::string md = read_text(dir / "bench.md");
  for (const char* text :
       {"## Memory by resolution", "| 16x9 |", "| 32x18 |", "## Fetch rate",
        "### What the fetches cost in place", "| coherent walks, level 0 (as the march's rays) |",
        "fetch_fraction.svg"})
    EXPECT_NE(md.find(text), std::string::npos) << text;
  const std::string svg = read_text(dir / "fetch_fraction.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace nimbus
