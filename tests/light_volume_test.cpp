// The light volume (optimise.light_volume, passes/light_volume_pass.h): it stands in for the
// light cone, so the optical depth the trace reads from it must stay close to what the cone gives
// at the same points, and with the switch off the frame must be the one rendered with the cone
// before the volume existed.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/packing.hpp>

#include "gpu_test_support.h"
#include "passes/light_volume_pass.h"
#include "renderer/renderer.h"
#include "shared/cloud_math.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;
using testing::validated_context;
using testing::ValidationGuard;

Renderer& renderer() {
  static Renderer r(validated_context());
  return r;
}

// The light-density debug view, 1 - exp(-tau / 2) of the largest optical depth toward the sun
// the march met along each ray, every pixel traced, no jitter.
std::vector<float> light_view(Scene scene, bool volume, uint32_t w, uint32_t h) {
  scene.optimise.light_volume = volume;
  scene.temporal.enabled = false;
  scene.march.jitter = false;
  RenderResult r = renderer().render(
      {.frame = {.scene = scene, .width = w, .height = h, .debug_view = NIMBUS_VIEW_LIGHT_DENSITY},
       .frames = 1,
       .output = FrameOutput::Hdr});
  std::vector<float> out(size_t(w) * h);
  for (size_t i = 0; i < out.size(); ++i) out[i] = glm::unpackHalf1x16(r.hdr[i * 4]);
  return out;
}

// A scene and the bounds of its comparison below.
struct Bound {
  const char* scene;
  double mean;
  float p90;
};

class ConeDepth : public ::testing::TestWithParam<Bound> {};

// At the march's in-cloud sample points the volume's optical depth follows the cone's: over the
// cloudy pixels the mean difference of 1 - exp(-tau / 2) stays small and nine in ten pixels are
// close (the volume is the cone at its texel centres, trilinear between). Measured at 128x72
// (32 texels across): cumulus mean 0.073 / p90 0.22, bench-40 0.034 / 0.09, sunset 0.19 / 0.43
// (a sun 2.5 degrees up sends the cone sideways through the far, kilometre-wide texels).
TEST_P(ConeDepth, VolumeMatchesTheConeAtTheSamplePoints) {
  ValidationGuard guard;
  const uint32_t w = 128, h = 72;
  const Bound bound = GetParam();
  Scene scene = embedded_scene(bound.scene);
  std::vector<float> cone = light_view(scene, false, w, h);
  std::vector<float> volume = light_view(scene, true, w, h);
  std::vector<float> diffs;
  double sum = 0, cone_sum = 0;
  for (size_t i = 0; i < cone.size(); ++i) {
    if (cone[i] < 0.02f && volume[i] < 0.02f) continue;  // clear sky, no lit sample
    float d = std::abs(volume[i] - cone[i]);
    diffs.push_back(d);
    sum += d;
    cone_sum += cone[i];
  }
  ASSERT_GT(diffs.size(), cone.size() / 20) << "the view shows too little cloud to compare";
  std::sort(diffs.begin(), diffs.end());
  const double mean = sum / double(diffs.size());
  const float p90 = diffs[diffs.size() * 9 / 10];
  std::printf("%s: %zu cloudy pixels, cone mean %.3f, |volume - cone| mean %.3f, p90 %.3f\n",
              bound.scene, diffs.size(), cone_sum / double(diffs.size()), mean, p90);
  EXPECT_LT(mean, bound.mean);
  EXPECT_LT(p90, bound.p90);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ConeDepth,
                         ::testing::Values(Bound{"cumulus", 0.1, 0.3f},
                                           Bound{"sunset", 0.25, 0.55f},
                                           Bound{"bench-40", 0.06, 0.15f}),
                         [](const auto& info) {
                           std::string n = info.param.scene;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// A volume that did not follow the cone would fail the test above; this one checks the test can
// fail: the sun turned away changes the cone's optical depth, and the comparison sees it.
TEST(ConeDepth, AnotherSunIsTooFarFromTheCone) {
  ValidationGuard guard;
  const uint32_t w = 128, h = 72;
  Scene scene = embedded_scene("cumulus");
  std::vector<float> cone = light_view(scene, false, w, h);
  scene.sun.elevation_deg = 80;
  scene.sun.azimuth_deg += 180;
  std::vector<float> other = light_view(scene, true, w, h);
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < cone.size(); ++i) {
    if (cone[i] < 0.02f && other[i] < 0.02f) continue;
    sum += std::abs(other[i] - cone[i]);
    ++n;
  }
  ASSERT_GT(n, 0u);
  EXPECT_GT(sum / double(n), 0.08);
}

// Without the switch the trace runs the cone shader with its inputs untouched: the frame is the
// cumulus golden committed before the light volume (tests/golden/cumulus-cone.png), byte for byte.
TEST(LightVolumeSwitch, OffRendersThePictureOfTheCone) {
  ValidationGuard guard;
  const uint32_t w = 192, h = 108;  // the golden size of render_test.cpp
  Scene scene = embedded_scene("cumulus");
  scene.optimise.light_volume = false;
  RenderResult r =
      renderer().render({.frame = {.scene = scene, .width = w, .height = h}, .frames = 4});
  fs::path golden = fs::path(NIMBUS_SOURCE_DIR) / "tests" / "golden" / "cumulus-cone.png";
  int gw, gh, n;
  unsigned char* data = stbi_load(golden.c_str(), &gw, &gh, &n, 4);
  ASSERT_TRUE(data) << "missing " << golden;
  std::vector<uint8_t> expected(data, data + size_t(gw) * gh * 4);
  stbi_image_free(data);
  ASSERT_EQ(gw, int(w));
  ASSERT_EQ(gh, int(h));
  size_t differing = 0;
  for (size_t i = 0; i < expected.size(); ++i) differing += expected[i] != r.ldr[i];
  EXPECT_EQ(differing, 0u) << "bytes differing from the cone's picture";
}

// The volume follows the frame's size within its bounds (its cost is texels x 7 cone samples).
TEST(LightVolumeSize, FollowsTheFrameWithinBounds) {
  EXPECT_EQ(light_volume_size(320, 180).across, 32u);
  EXPECT_EQ(light_volume_size(1280, 720).across, 106u);
  EXPECT_EQ(light_volume_size(16384, 16384).across, 160u);
  EXPECT_EQ(light_volume_size(1280, 720).layers, 16u);
}

// The warp and its inverse agree, and texels grow with distance from the camera.
TEST(LightVolumeMapping, WarpInvertsAndGrowsWithDistance) {
  const float radius = 60000;
  for (float d : {-59000.f, -12000.f, -300.f, 0.f, 5.f, 2500.f, 60000.f})
    EXPECT_NEAR(gpu::light_volume_unwarp(gpu::light_volume_warp(d, radius), radius), d,
                1e-3f * std::max(1.f, std::abs(d)));
  auto texel_m = [&](float d) {
    float w = gpu::light_volume_warp(d, radius);
    return gpu::light_volume_unwarp(w + 0.02f, radius) - d;
  };
  EXPECT_LT(texel_m(0), texel_m(5000));
  EXPECT_LT(texel_m(5000), texel_m(40000));
  EXPECT_NEAR(gpu::world_y_at_height({0, 0}, 1500), 1500, 1e-3);
  // 50 km away the ground has dropped by about d^2 / 2R.
  EXPECT_NEAR(gpu::world_y_at_height({50000, 0}, 1500), 1500 - 50000.0 * 50000.0 / (2 * 6372500),
              1.0);
}

}  // namespace
}  // namespace nimbus
