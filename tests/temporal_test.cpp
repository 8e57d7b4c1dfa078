// The temporal pipeline against full-resolution references (lavapipe, validation on): a static
// view converges, a moving camera stays close to the reference for each frame's camera, a
// cloud edge moving over clear sky leaves no trail, and the first frame shows no garbage.
#include <gtest/gtest.h>

#include <cstdio>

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

class StaticView : public ::testing::TestWithParam<std::string> {};

TEST_P(StaticView, ConvergesToTheFullResolutionReference) {
  ValidationGuard guard;
  Scene scene = embedded_scene(GetParam());
  std::vector<uint8_t> temporal = render_frames(scene, 16).back();
  auto diff = compare_rgba8(temporal, reference(scene, 0, 32));
  std::printf("%s static, 16 frames: PSNR %.1f dB against the converged reference\n",
              GetParam().c_str(), diff.psnr_db);
  EXPECT_GE(diff.psnr_db, 35.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, StaticView, ::testing::Values("cumulus", "bench-horizon"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

void expect_tracks_moving_camera(const Scene& scene, const char* what) {
  const uint32_t frames = 12, warm_up = 4;
  auto sequence = render_frames(scene, frames);
  double worst = 1e9;
  for (uint32_t f = warm_up; f < frames; ++f) {
    auto diff = compare_rgba8(sequence[f], reference(scene, f, 8));
    worst = std::min(worst, diff.psnr_db);
    EXPECT_GE(diff.psnr_db, 30.0) << what << " frame " << f;
  }
  std::printf("%s: worst PSNR %.1f dB over frames %u-%u\n", what, worst, warm_up, frames - 1);
}

TEST(MovingCamera, PanStaysCloseToEachFramesReference) {
  ValidationGuard guard;
  Scene scene = embedded_scene("cumulus");
  scene.path.yaw_dps = 90;  // 3 degrees a frame at 30 frames per second
  expect_tracks_moving_camera(scene, "pan 3 deg/frame");
}

TEST(MovingCamera, ForwardFlightStaysCloseToEachFramesReference) {
  ValidationGuard guard;
  Scene scene = embedded_scene("bench-horizon");
  scene.path.forward_mps = 1500;  // 50 m a frame (Mach 4.5: far faster than any aircraft)
  expect_tracks_moving_camera(scene, "forward 50 m/frame");
}

TEST(MovingCamera, WindMovingCloudEdgesLeaveNoTrail) {
  ValidationGuard guard;
  Scene scene = embedded_scene("bench-40");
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
  std::printf("wind 150 m/frame: %zu clear-sky pixels, %.2f%% show a trail\n", clear_pixels,
              100.0 * fraction);
  ASSERT_GT(clear_pixels, size_t(W * H / 10)) << "the test view needs clear sky";
  EXPECT_LT(fraction, 0.01);
}

TEST(Temporal, FirstFrameShowsNoGarbage) {
  ValidationGuard guard;
  Scene scene = embedded_scene("cumulus");
  std::vector<uint8_t> first = render_frames(scene, 1).front();
  auto diff = compare_rgba8(first, reference(scene, 0, 1));
  std::printf("first frame: PSNR %.1f dB against a full-resolution frame\n", diff.psnr_db);
  EXPECT_GE(diff.psnr_db, 25.0);
}

TEST(Temporal, TracesAQuarterOfTheRays) {
  ValidationGuard guard;
  Scene scene = embedded_scene("bench-40");
  RenderResult quarter = renderer().render({.frame = {.scene = scene, .width = W, .height = H}});
  scene.temporal.enabled = false;
  RenderResult full = renderer().render({.frame = {.scene = scene, .width = W, .height = H}});
  double ratio = double(full.counters.rays) / quarter.counters.rays;
  std::printf("rays per frame: full %u, temporal %u (%.2fx fewer)\n", full.counters.rays,
              quarter.counters.rays, ratio);
  EXPECT_NEAR(ratio, 4.0, 0.2);
}

}  // namespace
}  // namespace nimbus
