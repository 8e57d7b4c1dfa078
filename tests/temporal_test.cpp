// The temporal pipeline against full-resolution references (lavapipe, validation on): a static
// view converges, a moving camera stays close to the reference for each frame's camera, a
// cloud edge moving over clear sky leaves no trail, and the first frame shows no garbage; each
// for temporal.block 2 (one pixel of every 2x2 traced per frame) and 4 (one of every 4x4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <tuple>

#include "gpu_test_support.h"
#include "image_compare.h"
#include "renderer/renderer.h"

namespace nimbus {
namespace {
using testing::compare_rgba8;
using testing::validated_context;
using testing::ValidationGuard;

constexpr uint32_t W = 160, H = 90;

Renderer& renderer() {
  static Renderer r(validated_context());
  return r;
}

std::vector<std::vector<uint8_t>> render_frames(const Scene& scene, uint32_t frames) {
  std::vector<std::vector<uint8_t>> out;
  renderer().render({.frame = {.scene = scene, .width = W, .height = H},
                     .frames = frames,
                     .on_frame = [&](uint32_t, const RenderResult& r) { out.push_back(r.ldr); }});
  return out;
}

// Full resolution, no reprojection, twice the steps, the jittered frames averaged: what the
// temporal pipeline should converge to, for the scene as it stands at `frame` of its path.
std::vector<uint8_t> reference(const Scene& scene, uint64_t frame, uint32_t frames = 16) {
  Scene s = scene_at_frame(scene, frame);
  s.path.yaw_dps = s.path.pitch_dps = s.path.forward_mps = 0;
  s.temporal.enabled = false;
  s.march.min_steps *= 2;
  s.march.max_steps *= 2;
  return renderer().render({.frame = {.scene = s, .width = W, .height = H}, .frames = frames}).ldr;
}

// The scene with temporal.block = `block`.
Scene with_block(Scene scene, int block) {
  scene.temporal.block = float(block);
  return scene;
}

// Every test below runs for both blocks.
std::string block_name(const ::testing::TestParamInfo<int>& info) {
  return "block" + std::to_string(info.param);
}

class StaticView : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

// Each pixel gets 4 samples of its own: 16 frames with block 2, 64 with block 4.
TEST_P(StaticView, ConvergesToTheFullResolutionReference) {
  ValidationGuard guard;
  const auto& [name, block] = GetParam();
  Scene scene = with_block(embedded_scene(name), block);
  const uint32_t frames = 4 * block * block;
  std::vector<uint8_t> temporal = render_frames(scene, frames).back();
  // Judged against the reference at the time of the frame judged: the wind moves the clouds
  // (21 m over block 4's 64 frames), and the camera does not.
  auto diff = compare_rgba8(temporal, reference(scene, frames - 1, 32));
  std::printf("%s static, block %d, %u frames: PSNR %.1f dB against the converged reference\n",
              name.c_str(), block, frames, diff.psnr_db);
  // Measured 51.4 / 50.4 dB (cumulus / bench-horizon) with block 2, 49.2 / 47.7 with block 4. When
  // still pixels' history was clipped to the box of other pixels' samples (which loses what only
  // the pixel sees: a thin sunlit edge between traced rows), they measured 45.2 / 42.7 and
  // 38.8 / 36.1: the bound fails on that.
  EXPECT_GE(diff.psnr_db, 46.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, StaticView,
                         ::testing::Combine(::testing::Values("cumulus", "bench-horizon"),
                                            ::testing::Values(2, 4)),
                         [](const auto& info) {
                           std::string n = std::get<0>(info.param);
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n + "_block" + std::to_string(std::get<1>(info.param));
                         });

class Block : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(Blocks, Block, ::testing::Values(2, 4), block_name);

// `min_psnr`: 30 dB for block 2. Block 4 (not the default) reconstructs fast motion less well:
// each pixel is refreshed once in 16 frames and the clip box spans 12 pixels; its bounds are what
// it first measured less ~0.5 dB (docs/benchmarks.md, "temporal.block"), kept since.
void expect_tracks_moving_camera(const Scene& scene, const char* what, double min_psnr = 30.0) {
  // Warm-up: until every pixel has been traced once (4 frames with block 2, 16 with block 4).
  const uint32_t warm_up = uint32_t(scene.temporal.block * scene.temporal.block),
                 frames = warm_up + 8;
  auto sequence = render_frames(scene, frames);
  double worst = 1e9;
  for (uint32_t f = warm_up; f < frames; ++f) {
    auto diff = compare_rgba8(sequence[f], reference(scene, f, 8));
    worst = std::min(worst, diff.psnr_db);
    EXPECT_GE(diff.psnr_db, min_psnr) << what << " frame " << f;
  }
  std::printf("%s, block %g: worst PSNR %.1f dB over frames %u-%u\n", what, scene.temporal.block,
              worst, warm_up, frames - 1);
}

TEST_P(Block, PanStaysCloseToEachFramesReference) {
  ValidationGuard guard;
  Scene scene = with_block(embedded_scene("cumulus"), GetParam());
  scene.path.yaw_dps = 90;  // 3 degrees a frame at 30 frames per second
  // Block 4 measures 31.9 dB at worst over frames 16-23 (block 2: 37.9 over frames 4-11).
  expect_tracks_moving_camera(scene, "pan 3 deg/frame", GetParam() == 4 ? 28.5 : 30.0);
}

TEST_P(Block, ForwardFlightStaysCloseToEachFramesReference) {
  ValidationGuard guard;
  Scene scene = with_block(embedded_scene("bench-horizon"), GetParam());
  scene.path.forward_mps = 1500;  // 50 m a frame (Mach 4.5: far faster than any aircraft)
  // Block 4 measures 31.9 dB at worst over frames 16-23 (block 2: 37.5 over frames 4-11).
  expect_tracks_moving_camera(scene, "forward 50 m/frame", GetParam() == 4 ? 27.0 : 30.0);
}

TEST_P(Block, WindMovingCloudEdgesLeaveNoTrail) {
  ValidationGuard guard;
  Scene scene = with_block(embedded_scene("bench-40"), GetParam());
  scene.wind.speed_mps = 150;
  scene.path.frame_s = 1.0;  // clouds move 150 m a frame, a few pixels here
  const uint32_t frames = 12;
  auto sequence = render_frames(scene, frames);
  std::vector<uint8_t> truth = reference(scene, frames - 1, 8);
  Scene clear = scene_at_frame(scene, frames - 1);
  clear.clouds.coverage = 0;
  clear.temporal.enabled = false;
  clear.path.frame_s = 1.0;
  std::vector<uint8_t> sky =
      renderer().render({.frame = {.scene = clear, .width = W, .height = H}}).ldr;
  // Pixels that are clear sky in the reference: any cloud the temporal image shows there is a
  // trail the moving edges left behind.
  size_t clear_pixels = 0, trail = 0;
  for (size_t p = 0; p < truth.size(); p += 4) {
    bool is_sky = true, differs = false;
    for (int c = 0; c < 3; ++c) {
      is_sky = is_sky && std::abs(int(truth[p + c]) - int(sky[p + c])) <= 2;
      differs = differs || std::abs(int(sequence.back()[p + c]) - int(truth[p + c])) > 12;
    }
    clear_pixels += is_sky;
    trail += is_sky && differs;
  }
  double fraction = double(trail) / std::max<size_t>(clear_pixels, 1);
  std::printf("wind 150 m/frame, block %d: %zu clear-sky pixels, %.2f%% show a trail\n", GetParam(),
              clear_pixels, 100.0 * fraction);
  ASSERT_GT(clear_pixels, size_t(W * H / 10)) << "the test view needs clear sky";
  // Block 2: 0.34% measured; block 4: 0.84% (its clip box spans 12 pixels, so an edge that moved
  // keeps some of its old colour near it).
  EXPECT_LT(fraction, GetParam() == 4 ? 0.02 : 0.01);
}

// The sun moves while the camera stays (the demo's sun drag and "play the day" keep the
// history): still pixels' history must follow the new light, not hold the old one unclipped.
TEST_P(Block, SunMovedWithTheCameraStillLeavesNoOldLight) {
  ValidationGuard guard;
  const int block = GetParam();
  Scene scene = with_block(embedded_scene("cumulus"), block);
  auto live = std::make_shared<Scene>(scene);
  const uint32_t settle = uint32_t(4 * block * block),
                 frames = settle + uint32_t(block * block) + 8;
  std::vector<uint8_t> last;
  RenderRequest request{.frame = {.scene = scene, .width = W, .height = H},
                        .frames = frames,
                        .on_frame = [&](uint32_t f, const RenderResult& r) {
                          if (f + 1 == settle) live->sun.elevation_deg = 12;  // from 30
                          last = r.ldr;
                        }};
  request.frame.live = live;
  renderer().render(request);
  Scene moved = *live;
  auto diff = compare_rgba8(last, reference(moved, frames - 1, 16));
  std::printf("sun 30 -> 12 deg at frame %u, block %d: PSNR %.1f dB at frame %u\n", settle, block,
              diff.psnr_db, frames - 1);
  // Measured 34.1 dB (block 2) and 30.6 dB (block 4); with still pixels' history unclipped
  // whatever the sun does, 30.2 and 28.3.
  EXPECT_GE(diff.psnr_db, block == 4 ? 29.5 : 32.0);
}

TEST_P(Block, FirstFrameShowsNoGarbage) {
  ValidationGuard guard;
  Scene scene = with_block(embedded_scene("cumulus"), GetParam());
  std::vector<uint8_t> first = render_frames(scene, 1).front();
  auto diff = compare_rgba8(first, reference(scene, 0, 1));
  std::printf("first frame, block %d: PSNR %.1f dB against a full-resolution frame\n", GetParam(),
              diff.psnr_db);
  EXPECT_GE(diff.psnr_db, 25.0);
}

// Block 2 traces a quarter of the rays, block 4 a sixteenth.
TEST_P(Block, TracesOneRayPerBlock) {
  ValidationGuard guard;
  const int block = GetParam();
  Scene scene = with_block(embedded_scene("bench-40"), block);
  RenderResult part = renderer().render({.frame = {.scene = scene, .width = W, .height = H}});
  scene.temporal.enabled = false;
  RenderResult full = renderer().render({.frame = {.scene = scene, .width = W, .height = H}});
  double ratio = double(full.counters.rays) / part.counters.rays;
  std::printf("rays per frame, block %d: full %u, temporal %u (%.2fx fewer)\n", block,
              full.counters.rays, part.counters.rays, ratio);
  EXPECT_NEAR(ratio, block * block, 0.05 * block * block);
}

}  // namespace
}  // namespace nimbus
