// Timing capture: per-pass GPU times that add up to the frame and agree with the host's wall
// clock; `nimbus profile` and `nimbus bench` writing well-formed CSV, Chrome trace JSON,
// Markdown and SVG (at tiny sizes: the benchmark itself is not a test).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "csv_file.h"
#include "gpu_test_support.h"
#include "renderer/renderer.h"
#include "run_command.h"
#include "timing/capture_files.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;
using testing::validated_context;
using testing::ValidationGuard;

TEST(PassTimer, PassesAddUpToTheFrameAndTheFrameToTheWallClock) {
  ValidationGuard guard;
  Renderer renderer(validated_context());
  Scene scene = embedded_scene("bench-40");
  scene.temporal.enabled = false;  // a heavier frame: timing overheads matter less
  ProfileResult r =
      renderer.profile({.frame = {.scene = scene, .width = 160, .height = 90}, .frames = 4}, 1);
  ASSERT_EQ(r.frames.size(), 4u);
  ASSERT_EQ(r.wall_ms.size(), 4u);
  for (size_t i = 0; i < r.frames.size(); ++i) {
    const FrameTiming& f = r.frames[i];
    double sum = 0;
    for (const PassTiming& p : f.passes) {
      EXPECT_TRUE(std::isfinite(p.gpu_ms) && p.gpu_ms >= 0.0) << p.name << ": " << p.gpu_ms;
      EXPECT_TRUE(std::isfinite(p.cpu_record_ms) && p.cpu_record_ms >= 0.0) << p.name;
      sum += p.gpu_ms;
    }
    // Real time passed: a frame of 160x90 clouds takes milliseconds on lavapipe, not zero.
    EXPECT_GT(f.gpu_ms, 0.1) << "frame " << f.frame;
    EXPECT_GT(f.cpu_record_ms, 0.0) << "frame " << f.frame;
    EXPECT_NEAR(sum, f.gpu_ms, 1e-6 + 1e-9 * f.gpu_ms);
    // Each pass begins where the one before it ended: the passes tile the frame.
    double begin = 0;
    for (const PassTiming& p : f.passes) {
      EXPECT_NEAR(p.gpu_begin_ms, begin, 1e-6) << p.name;
      begin = p.gpu_begin_ms + p.gpu_ms;
    }
    EXPECT_EQ(f.frame, i + 1);  // warm-up frame 0 is not reported
    // The GPU's time fits inside the host's submit-to-fence time, and is most of it.
    EXPECT_LE(f.gpu_ms, r.wall_ms[i] * 1.05 + 0.5) << "frame " << f.frame;
    EXPECT_GE(f.gpu_ms, r.wall_ms[i] * 0.5) << "frame " << f.frame;
  }
  // The cloud trace is the expensive pass: dearer than any other. Not a fixed share of the
  // frame: at 160x90 the fixed-size passes weigh (the sky-view LUT took a fifth of it, the trace
  // 39%, in the sanitizer build on a busy machine).
  auto rows = summarize(r);
  auto trace = std::find_if(rows.begin(), rows.end(),
                            [](const PassSummary& s) { return s.name == "cloud trace"; });
  ASSERT_NE(trace, rows.end());
  for (const PassSummary& s : rows) {
    if (s.name != trace->name && s.name != "frame") {
      EXPECT_GT(trace->share, s.share) << s.name;
    }
  }
  EXPECT_GT(trace->share, 0.25);
  EXPECT_LE(trace->share, 1.0);
  std::printf("%s", pass_table(r).c_str());
}

std::vector<std::string> first_frame_passes(const ProfileResult& r) {
  std::vector<std::string> names;
  for (const PassTiming& p : r.frames.at(0).passes) names.push_back(p.name);
  return names;
}

// Both profiles go through the renderer's one frame runner and persistent store: the first frame
// of the first bakes the noise and makes the weather map, the second's makes nothing.
TEST(PassTimer, SecondProfileOfARendererTimesNoBake) {
  ValidationGuard guard;
  Renderer renderer(validated_context());
  const RenderRequest request{.frame = {.scene = default_scene(), .width = 32, .height = 18},
                              .frames = 1};
  std::vector<std::string> first = first_frame_passes(renderer.profile(request, 0));
  std::vector<std::string> second = first_frame_passes(renderer.profile(request, 0));
  auto has = [](const std::vector<std::string>& v, const char* name) {
    return std::find(v.begin(), v.end(), name) != v.end();
  };
  EXPECT_TRUE(has(first, "bake base noise"));
  EXPECT_TRUE(has(first, "weather map"));
  EXPECT_FALSE(has(second, "bake base noise"));
  EXPECT_FALSE(has(second, "weather map"));
  EXPECT_TRUE(has(first, "transmittance lut"));
  EXPECT_FALSE(has(second, "transmittance lut"));
  EXPECT_FALSE(has(second, "multiscatter lut"));
  EXPECT_TRUE(has(second, "cloud trace (quarter)"));
  EXPECT_TRUE(has(second, "sky view lut"));  // per frame: it follows the sun and the camera
  // 3 bakes, 7 + 5 mip levels, 1 weather map, 2 atmosphere LUTs, the profile LUT's upload
  EXPECT_EQ(first.size(), second.size() + 19);
}

int run(const std::string& args, std::string* output = nullptr) {
  CommandResult r = run_nimbus(args);
  if (output) *output = r.output;
  return r.exit_code;
}

size_t columns(const std::string& csv_line) {
  size_t n = 1;
  bool quoted = false;
  for (char c : csv_line) {
    if (c == '"') quoted = !quoted;
    n += !quoted && c == ',';
  }
  return n;
}

fs::path out_dir(const char* name) {
  fs::path d = fs::path(NIMBUS_TEST_OUTPUT_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(ProfileCommand, WritesCsvAndAChromeTraceWithOneEventPerPassPerFrame) {
  fs::path dir = out_dir("profile");
  std::string output;
  ASSERT_EQ(run("profile --validation --scene bench-40 --width 32 --height 18 --frames 3 --warmup "
                "1 --csv " +
                    (dir / "t.csv").string() + " --trace " + (dir / "t.json").string(),
                &output),
            0)
      << output;
  EXPECT_NE(output.find("cloud trace (quarter)"), std::string::npos) << output;

  auto csv = lines(dir / "t.csv");
  ASSERT_GT(csv.size(), 1u);
  EXPECT_EQ(csv[0], "frame,pass,gpu_begin_ms,gpu_ms,cpu_record_ms");
  for (size_t i = 1; i < csv.size(); ++i) EXPECT_EQ(columns(csv[i]), 5u) << csv[i];
  const size_t passes = (csv.size() - 1) / 3;
  EXPECT_EQ(csv.size() - 1, passes * 3);
  // Per frame: every pass's time finite and not negative, the frame's sum positive, and each
  // pass beginning where the previous one ended (the passes add up to the frame).
  std::map<int, double> frame_ms, next_begin;
  for (size_t i = 1; i < csv.size(); ++i) {
    std::vector<std::string> cells = split_csv(csv[i]);
    ASSERT_EQ(cells.size(), 5u) << csv[i];
    const int frame = std::stoi(cells[0]);
    const double begin = std::stod(cells[2]), ms = std::stod(cells[3]), cpu = std::stod(cells[4]);
    EXPECT_TRUE(std::isfinite(ms) && ms >= 0.0) << csv[i];
    EXPECT_TRUE(std::isfinite(cpu) && cpu >= 0.0) << csv[i];
    EXPECT_NEAR(begin, next_begin[frame], 1e-3) << csv[i];
    next_begin[frame] = begin + ms;
    frame_ms[frame] += ms;
  }
  EXPECT_EQ(frame_ms.size(), 3u);
  for (auto [frame, ms] : frame_ms) EXPECT_GT(ms, 0.0) << "frame " << frame;

  std::ifstream in(dir / "t.json");
  nlohmann::json trace = nlohmann::json::parse(in);  // throws (fails) if not valid JSON
  ASSERT_TRUE(trace["traceEvents"].is_array());
  size_t gpu = 0, cpu = 0;
  double gpu_dur = 0;
  std::set<int> frames;
  for (const auto& e : trace["traceEvents"]) {
    ASSERT_TRUE(e.contains("ph") && e.contains("pid") && e.contains("tid") && e.contains("name"));
    if (e["ph"] != "X") continue;
    ASSERT_TRUE(e["ts"].is_number() && e["dur"].is_number());
    EXPECT_GE(e["dur"].get<double>(), 0.0);
    EXPECT_TRUE(std::isfinite(e["dur"].get<double>()));
    if (e["cat"] == "gpu") gpu_dur += e["dur"].get<double>();
    frames.insert(e["args"]["frame"].get<int>());
    (e["cat"] == "gpu" ? gpu : cpu) += 1;
  }
  EXPECT_EQ(gpu, passes * 3);
  EXPECT_EQ(cpu, passes * 3);
  EXPECT_EQ(frames, (std::set<int>{1, 2, 3}));
  EXPECT_GT(gpu_dur, 0.0) << "the GPU track's events all last zero";
}

TEST(BenchCommand, WritesTheTablesAndTheChart) {
  fs::path dir = out_dir("bench");
  std::string output;
  ASSERT_EQ(
      run("bench --width 16 --height 9 --frames 1 --warmup 0 --resolutions 16x9,32x18 --out-dir " +
              dir.string(),
          &output),
      0)
      << output;
  auto csv = lines(dir / "bench.csv");
  ASSERT_EQ(csv.size(), 1u + 10 * 3);  // none, 7 switches alone, all but reprojection, all
  // The columns after volume_samples are the fetch rate's (bench_test.cpp checks them).
  EXPECT_EQ(csv[0],
            "configuration,view,gpu_ms,fps,speedup,rays,steps,density_samples,cheap_samples,light_"
            "samples,volume_samples,cloud_ms,fetches_3d,fetches_2d,fetches_3d_per_s,probe_3d_per_s,"
            "probe_coherent_3d_per_s,probe_cached_3d_per_s,probe_random_3d_per_s,fraction_of_"
            "probe,probe_2d_per_s,fetch_time_share,cloud_ms_priced_once,cloud_ms_fetches_twice,"
            "in_place_fetch_share,fetch_bound_ceiling");
  for (size_t i = 1; i < csv.size(); ++i) {
    std::vector<std::string> cells = split_csv(csv[i]);
    ASSERT_EQ(cells.size(), 26u) << csv[i];
    const double gpu_ms = std::stod(cells[2]), fps = std::stod(cells[3]),
                 speedup = std::stod(cells[4]);
    EXPECT_TRUE(std::isfinite(gpu_ms) && gpu_ms > 0.0) << csv[i];
    EXPECT_TRUE(std::isfinite(fps) && fps > 0.0) << csv[i];
    EXPECT_NEAR(fps, 1000.0 / gpu_ms, 0.01 * fps + 0.01) << csv[i];
    EXPECT_TRUE(std::isfinite(speedup) && speedup > 0.0) << csv[i];
    // Speed-ups are against "no optimisation" of the same view: that row is 1 by definition.
    if (cells[0] == "no optimisation") {
      EXPECT_NEAR(speedup, 1.0, 0.01) << csv[i];
    }
    EXPECT_GT(std::stoull(cells[5]), 0u) << "rays: " << csv[i];
  }
  std::ifstream md_in(dir / "bench.md");
  std::string md((std::istreambuf_iterator<char>(md_in)), {});
  for (const char* row : {"| no optimisation |", "| all but reprojection |", "| all |", "16x9 ms",
                          "32x18 ms", "transient memory, aliased"})
    EXPECT_NE(md.find(row), std::string::npos) << row;
  std::ifstream svg_in(dir / "speedups.svg");
  std::string svg((std::istreambuf_iterator<char>(svg_in)), {});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(BenchCommand, BadResolutionsAreRejected) {
  std::string output;
  EXPECT_EQ(run("bench --resolutions 320x --out-dir /tmp", &output), 2);
  EXPECT_NE(output.find("--resolutions: '320x' is not WIDTHxHEIGHT"), std::string::npos) << output;
}

}  // namespace
}  // namespace nimbus
