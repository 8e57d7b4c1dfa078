// Scene -> FrameParams on the CPU: every key lands in its own named field, the switch table
// sets exactly its flags, and the debug view names follow NIMBUS_DEBUG_VIEWS.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <string>
#include <vector>

#include "io/scene.h"
#include "renderer/frame_params.h"

namespace nimbus {
namespace {

TEST(FrameParams, EveryKeyReachesItsNamedField) {
  // Distinct values per key, so a swapped pair of fields shows.
  Scene s = scene_defaults();
  s.light = {.eccentricity = 0.11f,
             .silver_intensity = 0.22f,
             .silver_spread = 0.33f,
             .powder = 0.44f,
             .ambient = 0.55f,
             .precipitation_absorption = 0.66f,
             .multiple_scattering = 0.88f,
             .cone_length_m = 777};
  s.clouds = {.bottom_km = 1.25f,
              .top_km = 3.5f,
              .coverage = 0.7f,
              .density = 1.5f,
              .extinction_per_km = 30,
              .erosion = 0.45f};
  s.noise = {
      .base_period_km = 10, .detail_period_km = 2, .curl_period_km = 4, .curl_strength_m = 123};
  s.weather.period_km = 50;
  s.cirrus = {.coverage = 0.25f, .altitude_km = 8, .period_km = 20};
  s.march.min_steps = 40;
  s.march.max_steps = 100;
  s.march.max_distance_km = 70;
  s.god_rays = {.enabled = true, .strength = 0.6f, .samples = 32};
  s.temporal.clip_sigma = 3;
  s.wind.skew_m = 321;
  const gpu::FrameParams p = make_frame_params(s, 64, 32, 8, NIMBUS_VIEW_STEPS);

  EXPECT_EQ(p.light.eccentricity, 0.11f);
  EXPECT_EQ(p.light.silver_intensity, 0.22f);
  EXPECT_EQ(p.light.silver_spread, 0.33f);
  EXPECT_EQ(p.light.powder, 0.44f);
  EXPECT_EQ(p.light.ambient, 0.55f);
  EXPECT_EQ(p.light.precipitation_absorption, 0.66f);
  EXPECT_EQ(p.light.cone_length_m, 777.0f);
  EXPECT_EQ(p.light.multiple_scattering, 0.88f);
  EXPECT_EQ(p.clouds.bottom_m, 1250.0f);
  EXPECT_EQ(p.clouds.top_m, 3500.0f);
  EXPECT_EQ(p.clouds.coverage, 0.7f);
  EXPECT_EQ(p.clouds.density, 1.5f);
  EXPECT_EQ(p.clouds.extinction_per_m, 30.0f / 1000.0f);  // per metre, computed on the CPU
  EXPECT_EQ(p.clouds.erosion, 0.45f);
  EXPECT_EQ(p.noise.base_frequency, 1.0f / 10000.0f);
  EXPECT_EQ(p.noise.detail_frequency, 1.0f / 2000.0f);
  EXPECT_EQ(p.noise.curl_frequency, 1.0f / 4000.0f);
  EXPECT_EQ(p.noise.curl_strength_m, 123.0f);
  EXPECT_EQ(p.weather.frequency, 1.0f / 50000.0f);
  EXPECT_EQ(p.cirrus.coverage, 0.25f);
  EXPECT_EQ(p.cirrus.altitude_m, 8000.0f);
  EXPECT_EQ(p.cirrus.frequency, 1.0f / 20000.0f);
  EXPECT_EQ(p.march.min_steps, 40.0f);
  EXPECT_EQ(p.march.max_steps, 100.0f);
  EXPECT_EQ(p.march.max_distance_m, 70000.0f);
  EXPECT_GT(p.march.horizon_length_m, 1.0f);
  EXPECT_LE(p.march.horizon_length_m, p.march.max_distance_m);
  EXPECT_EQ(p.god_rays.strength, 0.6f);
  EXPECT_EQ(p.god_rays.enabled, 1.0f);
  EXPECT_EQ(p.god_rays.samples, 32.0f);
  EXPECT_EQ(p.temporal.clip_sigma, 3.0f);
  EXPECT_EQ(p.temporal.trace_scale, 2u);
  EXPECT_EQ(p.wind.skew_m, 321.0f);
  EXPECT_EQ(p.camera.altitude_m, s.camera.altitude_m);
  EXPECT_FLOAT_EQ(p.camera.tan_half_fov_x, p.camera.tan_half_fov_y * 2.0f);  // 64 x 32
  EXPECT_EQ(p.debug_view, NIMBUS_VIEW_STEPS);
  EXPECT_EQ(p.width, 64u);
  EXPECT_EQ(p.height, 32u);
  EXPECT_EQ(p.frame, 8u);
}

TEST(FrameParams, LinkPreviousKeepsThePreviousCameraAndWind) {
  Scene s = scene_defaults();
  gpu::FrameParams first = make_frame_params(s, 16, 16, 0, 0);
  EXPECT_EQ(first.temporal.has_history, 0.0f);
  s.camera.yaw_deg = 40;
  s.time_s = 100;
  gpu::FrameParams second = make_frame_params(s, 16, 16, 1, 0);
  link_previous(second, &first);
  EXPECT_EQ(second.temporal.has_history, 1.0f);
  EXPECT_EQ(second.prev_camera.forward, first.camera.forward);
  EXPECT_NE(second.prev_camera.forward, second.camera.forward);
  EXPECT_EQ(second.wind.prev_offset_m, first.wind.offset_m);
  EXPECT_NE(second.wind.prev_offset_m, second.wind.offset_m);
}

// With temporal.block b, b^2 consecutive frames trace each pixel of a b x b block once; two
// consecutive frames never trace the same pixel; each pixel's own
// sample count (which sets the blend and the ray-start jitter) advances once per b^2 frames.
TEST(FrameParams, TemporalBlockVisitsEveryPixelOnceInBlockSquaredFrames) {
  for (int block : {2, 4}) {
    Scene s = scene_defaults();
    s.temporal.block = float(block);
    const uint32_t n = uint32_t(block * block);
    std::vector<int> visits(n, 0);
    int previous_x = -10, previous_y = -10;
    for (uint32_t frame = 0; frame < 2 * n; ++frame) {
      gpu::FrameParams p = make_frame_params(s, 64, 32, frame, 0);
      EXPECT_EQ(p.temporal.trace_scale, uint32_t(block));
      const int x = int(p.temporal.trace_offset_x), y = int(p.temporal.trace_offset_y);
      ASSERT_LT(x, block);
      ASSERT_LT(y, block);
      if (frame < n) ++visits[size_t(y * block + x)];
      EXPECT_FALSE(x == previous_x && y == previous_y) << "block " << block << " frame " << frame;
      previous_x = x;
      previous_y = y;
      const gpu::FrameParams first = make_frame_params(s, 64, 32, frame % n, 0);
      EXPECT_EQ(p.march.jitter == first.march.jitter, frame < n) << "frame " << frame;
    }
    for (int v : visits) EXPECT_EQ(v, 1) << "block " << block;
  }
  Scene off = scene_defaults();
  off.temporal.enabled = false;
  off.temporal.block = 4;
  gpu::FrameParams p = make_frame_params(off, 64, 32, 5, 0);
  EXPECT_EQ(p.temporal.trace_scale, 1u);
  EXPECT_EQ(p.temporal.trace_offset_x + p.temporal.trace_offset_y, 0u);
}

// A pixel's first n = 2, 4, 8 ray-start offsets cover the step evenly (1/n apart, from 0): the
// default frame's two samples of a pixel (block 2, 8 frames) are 0 and 0.5, not 0.5 and 0.25.
TEST(FrameParams, APixelsFirstJittersCoverTheStepEvenly) {
  for (int block : {2, 4}) {
    Scene s = scene_defaults();
    s.temporal.block = float(block);
    const uint32_t per_sample = uint32_t(block * block);
    for (uint32_t count : {2u, 4u, 8u}) {
      std::vector<float> offsets;
      for (uint32_t k = 0; k < count; ++k)
        offsets.push_back(make_frame_params(s, 64, 32, k * per_sample, 0).march.jitter);
      std::sort(offsets.begin(), offsets.end());
      for (uint32_t k = 0; k < count; ++k)
        EXPECT_FLOAT_EQ(offsets[k], float(k) / float(count))
            << "block " << block << ", sample " << k << " of " << count;
    }
  }
}

TEST(SwitchTable, EachSwitchSetsExactlyItsOwnFlag) {
  uint32_t all = 0;
  for (const SceneSwitch& sw : scene_switches()) {
    EXPECT_EQ(std::popcount(sw.flag), 1) << sw.key;
    EXPECT_EQ(all & sw.flag, 0u) << sw.key << " shares a bit";
    all |= sw.flag;
    bool is_scene_switch = false;
    for (const SceneKey& k : scene_keys())
      is_scene_switch = is_scene_switch || (k.key == sw.key && k.type == SceneKeyType::Switch);
    EXPECT_TRUE(is_scene_switch) << sw.key << " is not a switch of the scene table";
  }
  Scene on = scene_defaults();  // every switch but the light volume is on by default
  for (const SceneSwitch& sw : scene_switches()) sw.field(on) = true;
  EXPECT_EQ(make_frame_params(on, 8, 8, 0, 0).flags, all);
  for (const SceneSwitch& sw : scene_switches()) {
    Scene off = on;
    sw.field(off) = false;
    EXPECT_FALSE(sw.is_on(off));
    EXPECT_EQ(make_frame_params(off, 8, 8, 0, 0).flags, all & ~sw.flag) << sw.key;
  }
}

// The thesis's six in its order, then the light volume (not in the thesis).
TEST(SwitchTable, TheThesisOptimisationsInItsOrder) {
  std::vector<std::string> bench;
  for (const SceneSwitch& sw : scene_switches())
    if (*sw.bench) bench.push_back(sw.bench);
  EXPECT_EQ(bench,
            (std::vector<std::string>{"cheap sampling", "cheap lighting", "temporal reprojection",
                                      "adaptive steps", "early termination", "empty-space skipping",
                                      "light volume"}));
}

TEST(DebugViews, NamesFollowTheShaderValues) {
  const auto& names = debug_view_names();
  EXPECT_EQ(names,
            (std::vector<std::string>{"none", "base-noise", "detail-noise", "weather", "density",
                                      "transmittance", "steps", "light-density"}));
  EXPECT_EQ(debug_view_labels()[NIMBUS_VIEW_LIGHT_DENSITY], "light density");
  EXPECT_EQ(names[NIMBUS_VIEW_BASE_NOISE], "base-noise");
  EXPECT_EQ(names[NIMBUS_VIEW_NONE], "none");
  EXPECT_EQ(names.size(), debug_view_labels().size());
}

}  // namespace
}  // namespace nimbus

namespace nimbus {
namespace {

// FrameParams.keys holds every Number, Integer and Switch key, in table order, each in its own
// field: set each key alone to a distinctive value and find it at that key's place.
TEST(FrameParams, SceneKeysBlockHoldsEveryKeyInTableOrder) {
  size_t index = 0;
  for (const SceneKey& key : scene_keys()) {
    if (key.type == SceneKeyType::Text) continue;
    Scene s = scene_defaults();
    float expected;
    if (key.type == SceneKeyType::Switch) {
      bool* field = scene_switch(s, key.key);
      ASSERT_NE(field, nullptr) << key.key;
      *field = !*field;
      expected = *field ? 1.0f : 0.0f;
    } else {
      float* field = scene_number(s, key.key);
      ASSERT_NE(field, nullptr) << key.key;
      *field = expected = static_cast<float>(key.min + (key.max - key.min) * 0.375);
    }
    const gpu::SceneKeys keys = make_scene_keys(s);
    const gpu::SceneKeys defaults = make_scene_keys(scene_defaults());
    const auto* values = reinterpret_cast<const float*>(&keys);
    const auto* default_values = reinterpret_cast<const float*>(&defaults);
    EXPECT_EQ(values[index], expected) << key.key << " is not field " << index;
    for (size_t other = 0; other < sizeof(gpu::SceneKeys) / sizeof(float); ++other) {
      if (other != index) {
        EXPECT_EQ(values[other], default_values[other]) << key.key << " also changed " << other;
      }
    }
    ++index;
  }
  EXPECT_EQ((index * sizeof(float) + 15) & ~size_t(15), sizeof(gpu::SceneKeys));
}

}  // namespace
}  // namespace nimbus
