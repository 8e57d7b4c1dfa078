// Each genus of the shipped genera table (scenes/profiles/genera.json) puts its cloud where its
// profile says: in a tall shell (1-11 km) under full coverage, with clouds.genus_type holding one
// genus over the whole sky, a level ray from a camera inside the genus's layer meets cloud and one
// from a height its profile leaves empty meets none (the density debug view, through the LUT the
// shaders sample; without the LUT the altostratus, altocumulus, congestus and anvil rows fail).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "hdr_frame.h"

namespace nimbus {
namespace {
using testing::ValidationGuard;

// The density view (1 - exp(-2 * integrated density / km)) of level rays, the two middle rows of
// a narrow view, from a camera at `altitude_km` in the sky of genus `type`.
// The genera table's sky in its tall shell (1-11 km), genus `type` over the whole sky.
Scene genus_sky(float type) {
  Scene s = scene_defaults();
  s.clouds.bottom_km = 1;
  s.clouds.top_km = 11;
  s.clouds.profiles = "profiles/genera.json";
  s.clouds.genus_type = type;
  return s;
}

double level_density(float type, float altitude_km) {
  Scene s = genus_sky(type);
  s.clouds.coverage = 2;
  s.weather.coverage_bias = 1;  // overcast everywhere: the profile alone decides the height
  s.camera.altitude_m = altitude_km * 1000;
  s.camera.pitch_deg = 0;
  s.camera.fov_deg = 10;
  s.march.max_distance_km = 20;
  s.march.jitter = false;
  s.temporal.enabled = false;
  const uint32_t w = 32, h = 18;
  RenderResult r = testing::hdr_renderer().render(
      {.frame = {.scene = s, .width = w, .height = h, .debug_view = NIMBUS_VIEW_DENSITY},
       .frames = 1,
       .output = FrameOutput::Hdr});
  double sum = 0;
  for (uint32_t y = h / 2 - 1; y <= h / 2; ++y)
    for (uint32_t x = 0; x < w; ++x) sum += glm::unpackHalf1x16(r.hdr[(size_t(y) * w + x) * 4]);
  return sum / (2.0 * w);
}

struct Genus {
  const char* name;
  float type;
  std::vector<float> inside_km, outside_km;  // camera heights in and clear of its layer
};
class CloudGenera : public ::testing::TestWithParam<Genus> {};

TEST_P(CloudGenera, DensityColumnHasTheProfilesHeightRange) {
  ValidationGuard guard;
  const Genus& g = GetParam();
  for (float km : g.inside_km) {
    const double d = level_density(g.type, km);
    std::printf("%s at %.2f km: %.3f (inside)\n", g.name, km, d);
    EXPECT_GT(d, 0.1) << g.name << " at " << km << " km";
  }
  for (float km : g.outside_km) {
    const double d = level_density(g.type, km);
    std::printf("%s at %.2f km: %.3f (outside)\n", g.name, km, d);
    EXPECT_LT(d, 0.01) << g.name << " at " << km << " km";
  }
}

// Heights from genera.json (relative height r is 1 + 10 r km).
INSTANTIATE_TEST_SUITE_P(Genera, CloudGenera,
                         ::testing::Values(Genus{"stratus", 0.0f, {1.25f}, {2.5f}},
                                           Genus{"stratocumulus", 0.17f, {1.4f}, {3.5f}},
                                           Genus{"altostratus", 0.33f, {5.95f}, {3.0f, 8.0f}},
                                           Genus{"altocumulus", 0.5f, {5.1f}, {3.0f, 7.0f}},
                                           Genus{"cumulus", 0.67f, {2.0f}, {5.5f}},
                                           Genus{"congestus", 0.83f, {5.0f}, {9.5f}},
                                           Genus{"cumulonimbus", 1.0f, {5.0f, 9.5f}, {}}),
                         [](const auto& info) { return std::string(info.param.name); });

// Where the altocumulus sky (the gallery's: clouds.genus_type 0.5, a 1.1 km layer in the 10 km
// shell, a band of 0.35-0.48) is seen from.
struct View {
  const char* name;
  float altitude_m, east_km, pitch_deg, fov_deg;
  bool finer;  // the band's steps are finer (not where rays march on under the band)
};

// Its density view, every pixel traced, the mean of `frames` jittered frames, with `steps` steps
// per ray and the occupied band on or off.
std::vector<float> altocumulus_density(const View& v, uint32_t steps, bool band, uint32_t frames) {
  Scene s = genus_sky(0.5f);
  s.weather.cells = 6;
  s.weather.coverage_bias = 0.5f;
  s.camera.altitude_m = v.altitude_m;
  s.camera.east_km = v.east_km;
  s.camera.pitch_deg = v.pitch_deg;
  s.camera.fov_deg = v.fov_deg;
  s.march.max_distance_km = 80;
  s.march.min_steps = s.march.max_steps = float(steps);
  s.optimise.occupied_band = band;
  s.optimise.early_termination = false;  // the view integrates the whole ray
  s.temporal.enabled = false;
  const uint32_t w = 96, h = 54;
  RenderResult r = testing::hdr_renderer().render(
      {.frame = {.scene = s, .width = w, .height = h, .debug_view = NIMBUS_VIEW_DENSITY},
       .frames = frames,
       .output = FrameOutput::Hdr});
  std::vector<float> out(size_t(w) * h);
  for (size_t i = 0; i < out.size(); ++i) out[i] = glm::unpackHalf1x16(r.hdr[i * 4]);
  return out;
}

double mean_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(double(a[i]) - double(b[i]));
  return sum / double(a.size());
}

class OccupiedBand : public ::testing::TestWithParam<View> {};

// optimise.occupied_band marches the genus's band alone: with many steps it finds the same cloud
// as the march across the whole shell (it cuts none off), and with few steps it comes closer to
// that converged view, its steps being ~8x finer. From the ground at the origin; from inside the
// band 100 km east of it, where the heights about the Earth's centre under the origin (the
// density's) are 785 m off those about the centre under the camera; and from 40 m above the
// band's bottom, looking just under the horizontal: rays that dip under the band and rise back
// into it, marched on through the gap (so with steps no finer than the shell's).
TEST_P(OccupiedBand, CutsNoCloudAndConvergesFaster) {
  ValidationGuard guard;
  const View& v = GetParam();
  const std::vector<float> converged = altocumulus_density(v, 2048, false, 4);
  double mean = 0;
  for (float x : converged) mean += x;
  mean /= double(converged.size());
  ASSERT_GT(mean, 0.05) << "the view shows too little cloud";
  const double band_converged = mean_difference(altocumulus_density(v, 512, true, 4), converged);
  const double band = mean_difference(altocumulus_density(v, 64, true, 8), converged);
  const double shell = mean_difference(altocumulus_density(v, 64, false, 8), converged);
  std::printf(
      "%s: mean density view %.3f; |band, 512 steps - shell, 2048| %.5f; 64 steps: band "
      "%.4f, shell %.4f\n",
      v.name, mean, band_converged, band, shell);
  EXPECT_LT(band_converged, 0.001 * mean);
  if (v.finer) {
    EXPECT_LT(band, 0.5 * shell);
  }
}

INSTANTIATE_TEST_SUITE_P(Altocumulus, OccupiedBand,
                         ::testing::Values(View{"from_the_ground", 50, 0, 14, 60, true},
                                           View{"inside_far_off_the_origin", 4700, 100, 0, 20,
                                                true},
                                           View{"grazing_its_bottom", 4560, 0, -0.3f, 2, false}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace nimbus
