// Properties of the temporal pipeline, against expectations worked out here rather than
// references rendered by the same shaders:
//   - reprojection of a static scene under a known camera turn fetches the history from the
//     pixel where that direction was last frame, by the pinhole camera's angles;
//   - the per-frame ray-start jitter makes frames differ, and their running mean converges.
#include <gtest/gtest.h>

#include <glm/gtc/packing.hpp>

#include "pass_rig.h"
#include "passes/cloud_trace_pass.h"
#include "passes/frame_params_pass.h"
#include "passes/reprojection_pass.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"

namespace nimbus {
namespace {

using testing::PassRig;
using testing::validated_context;
using testing::ValidationGuard;

constexpr double k_deg = M_PI / 180.0;

struct CameraTurn {
  const char* name;
  float yaw0, pitch0;  // last frame's camera, degrees
  float yaw1, pitch1;  // this frame's
};

class PropertyReprojection : public ::testing::TestWithParam<CameraTurn> {};

// Frame 0 stores, in the history, each pixel's own uv (R = u, G = v: the upsampled quarter
// image of a linear ramp is the same ramp). Frame 1 turns the camera; its samples are a -1/2
// checker, whose clip box (mean +- 1.5) holds all of [0, 1], so the history passes unclipped. An
// untraced pixel then shows the history fetched where its direction was on last frame's screen: its
// uv there. Along the centre row (pitch 0, odd height) a yaw only shifts the horizontal angle:
//   u_prev = 0.5 + 0.5 * tan(alpha + yaw1 - yaw0) / tan(fov_x / 2),  tan(alpha) = ndc_x tan(fov_x /
//   2);
// along the centre column (odd width) a pitch shifts the vertical angle the same way.
TEST_P(PropertyReprojection, HistoryComesFromWhereTheDirectionWasLastFrame) {
  ValidationGuard guard;
  const CameraTurn turn = GetParam();
  const uint32_t w = 65, h = 33, qw = (w + 1) / 2, qh = (h + 1) / 2;
  Scene scene = default_scene();
  scene.wind.speed_mps = 0;  // static clouds: only the camera moves
  scene.wind.updraft_mps = 0;
  Scene before = scene, now = scene;
  before.camera.yaw_deg = turn.yaw0;
  before.camera.pitch_deg = turn.pitch0;
  now.camera.yaw_deg = turn.yaw1;
  now.camera.pitch_deg = turn.pitch1;
  ASSERT_TRUE(scene.temporal.enabled);

  PassRig rig;
  RenderGraph graph;
  BufferHandle params =
      add_frame_params_pass(graph, [=](uint64_t frame, const gpu::FrameParams* previous) {
        gpu::FrameParams p = make_frame_params(frame == 0 ? before : now, w, h, frame, 0);
        link_previous(p, previous);
        return p;
      });
  std::vector<float> ramp, checker, depth;
  for (uint32_t y = 0; y < qh; ++y)
    for (uint32_t x = 0; x < qw; ++x) {
      // Frame 0 traces offset (0, 0): quarter texel (x, y) is full-resolution pixel (2x, 2y).
      const float u = (2.0f * x + 0.5f) / w, v = (2.0f * y + 0.5f) / h;
      ramp.insert(ramp.end(), {u, v, 0.0f, 0.5f});
      const float c = (x + y) % 2 ? 2.0f : -1.0f;
      checker.insert(checker.end(), {c, c, c, c});
      depth.insert(depth.end(), {3000.0f, 0, 0, 0});  // any depth: a turn moves all alike
    }
  ImageHandle clouds = rig.input(graph, "clouds", qw, qh, ramp);
  ImageHandle cloud_depth = rig.input(graph, "depth", qw, qh, depth);
  ImageHandle result = add_reprojection_pass(graph, params, {clouds, cloud_depth, {}}, w, h);
  size_t out = rig.read_back(graph, result);
  std::vector<uint16_t> frame0;
  rig.run(std::move(graph), 2, {}, [&](uint32_t frame) {
    if (frame == 0) {
      frame0 = rig.result<uint16_t>(out);
      rig.rewrite(clouds, checker);
    }
  });
  std::vector<uint16_t> frame1 = rig.result<uint16_t>(out);
  auto channel = [&](const std::vector<uint16_t>& img, uint32_t x, uint32_t y, int c) {
    return double(glm::unpackHalf1x16(img[(size_t(y) * w + x) * 4 + c]));
  };
  // Frame 0 has no history: the upsampled ramp, each pixel its own uv.
  for (uint32_t x = 0; x + 1 < w; ++x)
    ASSERT_NEAR(channel(frame0, x, h / 2, 0) * w, x + 0.5, 0.05) << "frame 0 pixel " << x;

  const double tan_y = std::tan(0.5 * scene.camera.fov_deg * k_deg);
  const double tan_x = tan_y * double(w) / h;
  const bool yaw = turn.yaw0 != turn.yaw1;
  const double turn_rad =
      yaw ? (turn.yaw1 - turn.yaw0) * k_deg : (turn.pitch1 - turn.pitch0) * k_deg;
  const uint32_t n = yaw ? w : h;
  const double tan_half = yaw ? tan_x : tan_y;
  int checked = 0;
  double largest_shift = 0;
  for (uint32_t i = 1; i + 1 < n; ++i) {
    const uint32_t x = yaw ? i : w / 2, y = yaw ? h / 2 : i;
    // Frame 1 traces offset (1, 1): skip its traced pixels, where the new sample blends in.
    if (x % 2 == 1 && y % 2 == 1) continue;
    const double ndc = (i + 0.5) / n * 2.0 - 1.0;
    // Screen x grows to the east (yaw +); screen y grows downward (pitch -).
    const double angle =
        yaw ? std::atan(ndc * tan_half) + turn_rad : std::atan(-ndc * tan_half) + turn_rad;
    const double prev_ndc = yaw ? std::tan(angle) / tan_half : -std::tan(angle) / tan_half;
    const double prev_pixel = (prev_ndc * 0.5 + 0.5) * n;
    if (prev_pixel < 1.5 || prev_pixel > n - 1.5) continue;  // off screen or at the border
    const double got = channel(frame1, x, y, yaw ? 0 : 1) * n;
    EXPECT_NEAR(got, prev_pixel, 0.15) << turn.name << ": pixel (" << x << ", " << y << ")";
    largest_shift = std::max(largest_shift, std::abs(prev_pixel - (i + 0.5)));
    ++checked;
  }
  EXPECT_GE(checked, int(n) / 3);
  EXPECT_GT(largest_shift, 3.0) << "the turn should move content by several pixels";
}

INSTANTIATE_TEST_SUITE_P(Turns, PropertyReprojection,
                         ::testing::Values(CameraTurn{"yaw_right", 0, 0, 4, 0},
                                           CameraTurn{"yaw_left", 30, 0, 25, 0},
                                           CameraTurn{"pitch_up", 10, 5, 10, 13}),
                         [](const auto& info) { return std::string(info.param.name); });

// Without temporal reprojection a static camera's frames are averaged, each with its own
// Halton ray-start offset: the running mean changes every frame (the frames differ), by less
// and less (it converges, about as 1/n), and not at all when the jitter is off.
std::vector<std::vector<uint16_t>> running_means(bool jitter, uint32_t frames) {
  static Renderer renderer(validated_context());
  Scene scene = embedded_scene("bench-40");
  scene.temporal.enabled = false;
  scene.march.jitter = jitter;
  std::vector<std::vector<uint16_t>> means;
  renderer.render({.frame = {.scene = scene, .width = 48, .height = 27},
                   .frames = frames,
                   .output = FrameOutput::Hdr,
                   .on_frame = [&](uint32_t, const RenderResult& r) { means.push_back(r.hdr); }});
  return means;
}

double mean_abs_difference(const std::vector<uint16_t>& a, const std::vector<uint16_t>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3)
      sum += std::abs(double(glm::unpackHalf1x16(a[i])) - double(glm::unpackHalf1x16(b[i])));
  return sum / (a.size() / 4 * 3);
}

TEST(PropertyJitter, JitteredFramesDifferAndTheirMeanConverges) {
  ValidationGuard guard;
  const uint32_t n = 16;
  auto means = running_means(true, n);
  // Without jitter every frame is the same image: its mean moves only by half-float rounding.
  auto fixed = running_means(false, 4);
  ASSERT_EQ(means.size(), n);
  ASSERT_EQ(fixed.size(), 4u);
  std::vector<double> step(n, 0);
  for (uint32_t i = 1; i < n; ++i) step[i] = mean_abs_difference(means[i], means[i - 1]);
  for (uint32_t i = 1; i < 4; ++i) {
    const double rounding = mean_abs_difference(fixed[i], fixed[i - 1]);
    std::printf("frame %u: running mean moves %.6f with jitter, %.6f without\n", i, step[i],
                rounding);
    EXPECT_GT(step[i], 5 * rounding) << "frame " << i << " is (nearly) the frame before it";
  }
  std::printf("running-mean change per frame: 1: %.5f, 2: %.5f, 4: %.5f, 8: %.5f, 15: %.5f\n",
              step[1], step[2], step[4], step[8], step[15]);
  // The mean of n samples moves by ~1/n of a sample's spread when one more arrives.
  const double early = (step[1] + step[2]) / 2, late = (step[13] + step[14] + step[15]) / 3;
  EXPECT_LT(late, early / 3) << "the running mean does not settle";
}

}  // namespace
}  // namespace nimbus
