// Lightning through the renderer (lavapipe, validation on): a flash lights the storm cell's
// cloud and nothing beyond its reach, the same in every run, and the temporal pipeline leaves
// no ghost of it once it has ended.
#include <gtest/gtest.h>

#include <cstdio>

#include "hdr_frame.h"
#include "image_compare.h"
#include "renderer/lightning.h"

namespace nimbus {
namespace {
using testing::compare_rgba8;
using testing::hdr_renderer;
using testing::render_hdr;
using testing::ValidationGuard;

// A strike of the storm scene with every bolt dark for a second before it and after its flash,
// so the frames around it see this one flash alone.
Strike lone_strike(const Scene& s) {
  for (double t = 5.0; t < 600.0; t += 0.5) {
    Strike st = latest_strike(s, 0, t);
    bool alone = true;
    for (double u = st.time_s - 1.0; u < st.time_s + k_flash_s + 1.0 && alone; u += 0.01)
      for (uint32_t k = 0; k < NIMBUS_MAX_BOLTS; ++k) {
        Strike other = latest_strike(s, k, u);
        if (other.time_s != st.time_s && flash_envelope(u - other.time_s, other.seed) > 0.0f)
          alone = false;
      }
    if (alone && st.time_s > 5.0) {
      std::printf("lone strike at %.4f s\n", st.time_s);
      return st;
    }
  }
  ADD_FAILURE() << "no lone strike in 10 minutes";
  return {};
}

TEST(Lightning, FlashBrightensTheCellAndNothingBeyondItsReach) {
  ValidationGuard guard;
  constexpr uint32_t w = 64, h = 36;
  // A small cell ahead and to the left (bearing -45 degrees, 11 km away) and a faint flash
  // (reach 10 km): the right quarter of the view passes 10.4 km from it at the closest.
  Scene s = embedded_scene("storm");
  s.camera.fov_deg = 90;
  s.lightning.east_km = -8;
  s.lightning.north_km = 8;
  s.lightning.radius_km = 0.5;
  s.lightning.intensity = 20;
  const Strike st = lone_strike(s);
  s.time_s = float(st.time_s + 0.004);
  Scene dark = s;
  dark.lightning.enabled = false;
  const testing::Hdr lit = render_hdr(s, w, h), unlit = render_hdr(dark, w, h);
  const double left = lit.columns(0, w / 2) / unlit.columns(0, w / 2);
  std::printf("flash: left half %.2fx as bright, right quarter %.6fx\n", left,
              lit.columns(3 * w / 4, w) / unlit.columns(3 * w / 4, w));
  EXPECT_GT(left, 1.2);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 3 * w / 4; x < w; ++x)
      ASSERT_EQ(lit.at(x, y), unlit.at(x, y)) << x << "," << y;
}

TEST(Lightning, FlashesAreTheSameInEveryRun) {
  ValidationGuard guard;
  Scene s = embedded_scene("storm");
  s.time_s = float(lone_strike(s).time_s + 0.05);
  const testing::Hdr a = render_hdr(s, 48, 27), b = render_hdr(s, 48, 27);
  EXPECT_EQ(a.pixels, b.pixels);
}

// The storm with its temporal pipeline, from 6 frames before a lone strike to 2 frames after its
// flash: the frame after the flash must be the unlit storm's frame, as the temporal tests ask of
// a moving camera (30 dB against each frame's reference).
TEST(Lightning, NoGhostOnceTheFlashEnds) {
  ValidationGuard guard;
  constexpr uint32_t w = 96, h = 54;
  Scene s = embedded_scene("storm");
  const Strike st = lone_strike(s);
  const double frame_s = s.path.frame_s;
  s.time_s = float(st.time_s - 6 * frame_s);
  const auto flash_frames = uint32_t(k_flash_s / frame_s) + 1;
  const uint32_t frames = 6 + flash_frames + 2;
  auto sequence = [&](const Scene& scene) {
    std::vector<std::vector<uint8_t>> out;
    hdr_renderer().render(
        {.frame = {.scene = scene, .width = w, .height = h},
         .frames = frames,
         .on_frame = [&](uint32_t, const RenderResult& r) { out.push_back(r.ldr); }});
    return out;
  };
  Scene dark = s;
  dark.lightning.enabled = false;
  const auto lit = sequence(s), unlit = sequence(dark);
  const double during = compare_rgba8(lit[7], unlit[7]).psnr_db;
  // The first frame with every bolt dark again, and the one after it.
  uint32_t first_dark = 7;
  while (make_lightning_block(scene_at_frame(s, first_dark)).lit > 0.0f) ++first_dark;
  ASSERT_LT(first_dark + 1, frames);
  double after = 1e9;
  for (uint32_t f = first_dark; f < first_dark + 2; ++f)
    after = std::min(after, compare_rgba8(lit[f], unlit[f]).psnr_db);
  // The flash's light left in the frames after it, as a fraction of the light it added at its
  // brightest frame: the mean 8-bit excess over the unlit frame.
  auto excess = [&](uint32_t f) {
    double sum = 0;
    for (size_t i = 0; i < lit[f].size(); ++i) sum += double(lit[f][i]) - double(unlit[f][i]);
    return sum / double(lit[f].size());
  };
  double peak = 0;
  for (uint32_t f = 6; f < first_dark; ++f) peak = std::max(peak, excess(f));
  const double ghost = std::max(excess(first_dark), excess(first_dark + 1)) / peak;
  std::printf("ghost: %.4f of the flash's peak excess\n", ghost);
  // Measured 0.016 (the history tightened where the flash changed the light); 0.126 with the
  // reprojection as it was before lightning, which this bound fails.
  EXPECT_LT(ghost, 0.05);
  std::printf("flash frame %.1f dB from the unlit one; frames %u-%u after the flash: %.1f dB\n",
              during, first_dark, first_dark + 1, after);
  EXPECT_LT(during, 25.0) << "the flash must show";
  EXPECT_GE(after, 30.0);
}

}  // namespace
}  // namespace nimbus
