// Lightning on the CPU (renderer/lightning.h): the flash envelope's shape, the seeded schedule
// (rate, spacing, determinism, positions inside the storm cell) and the FrameParams block.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/frame_params.h"
#include "renderer/lightning.h"

namespace nimbus {
namespace {

Scene storm() {
  Scene s = embedded_scene("storm");
  EXPECT_TRUE(s.lightning.enabled);
  return s;
}

TEST(FlashEnvelope, RisesFastFlickersAndDecaysToDark) {
  for (uint32_t strike = 0; strike < 50; ++strike) {
    EXPECT_EQ(flash_envelope(-0.001, strike), 0.0f);
    EXPECT_EQ(flash_envelope(k_flash_s, strike), 0.0f);
    EXPECT_EQ(flash_envelope(k_flash_s + 1.0, strike), 0.0f);
    // Fast rise: near its peak 4 ms after the strike.
    EXPECT_GT(flash_envelope(0.004, strike), 0.85f) << strike;
    // Flicker: a restrike makes the light rise again at least once after the first peak.
    int rises = 0;
    float last = flash_envelope(0.004, strike), peak = last;
    for (double t = 0.005; t < k_flash_s; t += 0.001) {
      float e = flash_envelope(t, strike);
      EXPECT_GE(e, 0.0f);
      EXPECT_LE(e, 1.0f);
      if (e > last + 1e-3f) ++rises;
      peak = std::max(peak, e);
      last = e;
    }
    EXPECT_GE(rises, 1) << strike;
    EXPECT_NEAR(peak, 1.0f, 0.15f);
    // Decay: under a fifth of the peak for the last 50 ms, under 4% for the last 20 ms.
    EXPECT_LT(flash_envelope(k_flash_s - 0.05, strike), 0.2f) << strike;
    EXPECT_LT(flash_envelope(k_flash_s - 0.02, strike), 0.04f) << strike;
  }
}

TEST(LightningSchedule, KeepsTheRateAndOneFlashPerBolt) {
  Scene s = storm();
  const double minutes = 10.0;
  int strikes = 0;
  for (uint32_t k = 0; k < NIMBUS_MAX_BOLTS; ++k) {
    double last = -1e9;
    for (double t = 0.0; t < minutes * 60.0; t += 0.05) {
      Strike st = latest_strike(s, k, t);
      EXPECT_LE(st.time_s, t);
      if (st.time_s != last) {
        if (last > -1e9) {
          EXPECT_GE(st.time_s - last, k_flash_s) << "bolt " << k;
        }
        if (st.time_s >= 0.0) ++strikes;
        last = st.time_s;
      }
    }
  }
  EXPECT_NEAR(strikes / minutes, s.lightning.rate_per_min, 0.05 * s.lightning.rate_per_min);
}

TEST(LightningSchedule, IsSeededAndDeterministic) {
  Scene a = storm(), b = storm();
  b.lightning.seed += 1;
  int same_time = 0;
  for (uint32_t k = 0; k < NIMBUS_MAX_BOLTS; ++k)
    for (double t = 10.0; t < 60.0; t += 7.0) {
      Strike x = latest_strike(a, k, t), y = latest_strike(a, k, t), z = latest_strike(b, k, t);
      EXPECT_EQ(x.time_s, y.time_s);
      EXPECT_EQ(x.position, y.position);
      if (x.time_s == z.time_s) ++same_time;
    }
  EXPECT_EQ(same_time, 0) << "another seed gives other strikes";
}

TEST(LightningSchedule, StrikesInsideTheCellAndTheCloud) {
  Scene s = storm();
  const glm::vec2 centre(s.lightning.east_km * 1000.0f, -s.lightning.north_km * 1000.0f);
  for (uint32_t k = 0; k < NIMBUS_MAX_BOLTS; ++k)
    for (double t = 0.0; t < 600.0; t += 3.1) {
      glm::vec3 p = latest_strike(s, k, t).position;
      EXPECT_LE(glm::distance(glm::vec2(p.x, p.z), centre), s.lightning.radius_km * 1000.0f + 1.0f);
      // Within the shell's lower half (the earth's curve lowers y by under 5 m at 8 km).
      EXPECT_GT(p.y, s.clouds.bottom_km * 1000.0f);
      EXPECT_LT(p.y, 0.5f * (s.clouds.bottom_km + s.clouds.top_km) * 1000.0f + 10.0f);
    }
}

TEST(LightningBlock, OffByDefaultAndLitDuringAFlash) {
  Scene off = embedded_scene("cumulus");
  gpu::FrameParams p = make_frame_params(off, 8, 8, 0, 0);
  EXPECT_EQ(p.lightning.lit, 0.0f);
  for (int k = 0; k < NIMBUS_MAX_BOLTS; ++k) EXPECT_EQ(p.lightning.bolts[k].w, 0.0f);

  Scene s = storm();
  Strike st = latest_strike(s, 0, 30.0);
  s.time_s = float(st.time_s + 0.01);
  gpu::FrameParams lit = make_frame_params(s, 8, 8, 0, 0);
  EXPECT_EQ(lit.lightning.lit, 1.0f);
  EXPECT_GT(lit.lightning.bolts[0].w, 0.5f * s.lightning.intensity * 1e6f);
  const glm::vec3 c = lit.lightning.color;
  EXPECT_NEAR(0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b, 1.0f, 1e-4f);
  EXPECT_GT(lit.lightning.color.b, lit.lightning.color.r) << "8000 K is blue-white";
  // The frame after it, linked to it: unchanged only if the intensities are.
  s.time_s += float(k_flash_s);
  gpu::FrameParams after = make_frame_params(s, 8, 8, 1, 0);
  link_previous(after, &lit);
  EXPECT_EQ(after.lightning.prev_intensity[0], lit.lightning.bolts[0].w);
  EXPECT_EQ(after.lightning.changed, 1.0f);
  // Without lightning nothing ever changes.
  gpu::FrameParams next = make_frame_params(off, 8, 8, 1, 0);
  link_previous(next, &p);
  EXPECT_EQ(next.lightning.changed, 0.0f);
}

}  // namespace
}  // namespace nimbus
