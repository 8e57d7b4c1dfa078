// Weather over time on the GPU (validation on): the weather map of a scene with two weather
// states, read back every frame of a sequence. Over the transition every texel's coverage moves
// monotonically from state A's value to state B's, the map changes every frame in between and
// not outside, half-way through it is A in some places and B in others (not a cross-fade), and
// two runs give the same frames. A bad state image is refused before the device exists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/scene.h"
#include "pass_rig.h"
#include "renderer/weather_over_time.h"
#include "run_command.h"
#include "test_folder.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

// States at 0 s and 20 s, an 80 s transition, a frame every 10 s: frames 0-2 are A, 3-9 the
// transition (t = 30 ... 90 s), 10-11 B.
constexpr uint32_t k_frames = 12, k_first_moving = 3, k_first_b = 10, k_middle = 6;
constexpr const char* k_scene = R"({
  "path": {"frame_s": 10},
  "weather": {"transition_s": 80},
  "weather_states": [{"at_s": 0, "seed": 3, "coverage_bias": -0.25},
                     {"at_s": 20, "seed": 11, "coverage_bias": 0.3, "precipitation_bias": 0.5}]})";

// The weather map (RGBA8: coverage, precipitation, type) of every frame.
std::vector<std::vector<uint8_t>> map_frames() {
  testing::PassRig rig;
  RenderGraph graph;
  HostBuffers buffers = HostBuffers::planning_only();  // generated states upload nothing
  const Scene scene = parse_scene(k_scene, "transition.json");
  const ImageHandle map = add_weather_over_time(graph, scene, buffers, nullptr);
  const size_t readback = rig.read_back(graph, map);
  std::vector<std::vector<uint8_t>> frames;
  rig.run(std::move(graph), k_frames, {},
          [&](uint32_t) { frames.push_back(rig.result<uint8_t>(readback)); });
  return frames;
}

const std::vector<std::vector<uint8_t>>& maps() {
  static const std::vector<std::vector<uint8_t>> m = map_frames();
  return m;
}

// The coverage (R) of every texel, one vector per frame.
const std::vector<std::vector<uint8_t>>& frames() {
  static const std::vector<std::vector<uint8_t>> f = [] {
    std::vector<std::vector<uint8_t>> out;
    for (const std::vector<uint8_t>& rgba : maps()) {
      std::vector<uint8_t> r(rgba.size() / 4);
      for (size_t i = 0; i < r.size(); ++i) r[i] = rgba[i * 4];
      out.push_back(std::move(r));
    }
    return out;
  }();
  return f;
}

void states_hold_outside_the_transition() {
  for (uint32_t f = 1; f < k_first_moving; ++f) EXPECT_TRUE(maps()[f] == maps()[0]) << f;
  for (uint32_t f = k_first_b + 1; f < k_frames; ++f)
    EXPECT_TRUE(maps()[f] == maps()[k_first_b]) << f;
  EXPECT_TRUE(frames()[0] != frames()[k_first_b]);
}

// Every frame of the first three quarters (B, mostly cloud, has turned everywhere a little
// before the end: weather_blend.comp).
void map_changes_every_frame_of_the_transition() {
  for (uint32_t f = k_first_moving; f < k_first_moving + (k_first_b - k_first_moving) * 3 / 4; ++f)
    EXPECT_TRUE(maps()[f] != maps()[f - 1]) << "frame " << f << " is frame " << f - 1 << " again";
}

void coverage_moves_monotonically_from_a_to_b() {
  const auto& a = frames()[0];
  const auto& b = frames()[k_first_b];
  size_t wrong_way = 0, moved = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const int direction = b[i] > a[i] ? 1 : b[i] < a[i] ? -1 : 0;
    moved += direction != 0;
    for (uint32_t f = 1; f < k_frames; ++f)
      if ((int(frames()[f][i]) - int(frames()[f - 1][i])) * direction < 0 ||
          (direction == 0 && frames()[f][i] != a[i]))
        ++wrong_way;
  }
  EXPECT_EQ(wrong_way, 0u);
  EXPECT_GT(moved, a.size() / 2) << "the two states should differ over most of the map";
  // The fixed point that changes most, printed: its coverage frame by frame.
  size_t point = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::abs(int(b[i]) - int(a[i])) > std::abs(int(b[point]) - int(a[point]))) point = i;
  std::string values;
  for (const auto& f : frames()) values += std::to_string(f[point]) + " ";
  std::printf("coverage at texel %zu: %s\n", point, values.c_str());
}

void half_way_the_map_is_a_in_places_and_b_in_others() {
  const auto& a = frames()[0];
  const auto& b = frames()[k_first_b];
  const auto& mid = frames()[k_middle];
  size_t differing = 0, still_a = 0, already_b = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::abs(int(b[i]) - int(a[i])) < 32) continue;
    ++differing;
    still_a += mid[i] == a[i];
    already_b += mid[i] == b[i];
  }
  EXPECT_GT(differing, 0u);
  const double a_share = double(still_a) / differing, b_share = double(already_b) / differing;
  std::printf("half-way: %.1f%% still A, %.1f%% already B, %.1f%% on the edge\n", 100 * a_share,
              100 * b_share, 100 * (1 - a_share - b_share));
  // A cross-fade leaves no such texel exactly at either end; a moving edge leaves most.
  EXPECT_GT(a_share, 0.15);
  EXPECT_GT(b_share, 0.15);
  EXPECT_GT(a_share + b_share, 0.6);
}

// One test for the four checks of one run: every test of a binary is a process of its own.
TEST(WeatherTransition, CoverageGrowsFromAToBAcrossTheMap) {
  testing::ValidationGuard guard;
  ASSERT_EQ(maps().size(), k_frames);
  states_hold_outside_the_transition();
  map_changes_every_frame_of_the_transition();
  coverage_moves_monotonically_from_a_to_b();
  half_way_the_map_is_a_in_places_and_b_in_others();
}

TEST(WeatherTransition, TwoRunsGiveTheSameFrames) {
  testing::ValidationGuard guard;
  EXPECT_TRUE(map_frames() == maps());
}

TEST(WeatherTransition, AnUnreadableStateImageIsRefusedBeforeTheDevice) {
  const fs::path dir = fresh_test_folder("weather_transition");
  const fs::path scene = dir / "bad.json";
  std::ofstream(scene)
      << R"({"weather_states": [{"at_s": 0}, {"at_s": 600, "image": "none.png"}]})";
  CommandResult r = run_nimbus("render --width 32 --height 18 --device no-such-device --scene " +
                               scene.string() + " --out " + (dir / "x.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("none.png"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
}  // namespace nimbus
