// The atmosphere on the GPU (lavapipe in CI, validation and synchronization validation on): the
// sun's whole range gives a finite, visible picture with a blue sky overhead through civil
// twilight; the horizon outshines the zenith at noon; the sun's disc is the brightest thing in a
// clear sky and hidden under an overcast; the LUTs that depend on the atmosphere alone are baked
// again only when a sky.* key changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/packing.hpp>

#include "gpu_test_support.h"
#include "hdr_frame.h"
#include "renderer/renderer.h"

namespace nimbus {
namespace {
using testing::Hdr;
using testing::luminance;
using testing::render_hdr;
using testing::ValidationGuard;

Scene clear_sky(float sun_elevation) {
  Scene s = default_scene();
  s.clouds.coverage = 0;
  s.god_rays.enabled = false;
  s.sun.elevation_deg = sun_elevation;
  return s;
}

// The sky straight overhead: the centre of a view pitched up 89 degrees.
glm::vec3 zenith(float sun_elevation) {
  Scene s = clear_sky(sun_elevation);
  s.camera.pitch_deg = 89;
  Hdr img = render_hdr(s, 32, 18);
  return img.at(16, 9);
}

TEST(Atmosphere, SunSweepGivesFiniteVisibleFramesAndABlueZenithThroughCivilTwilight) {
  ValidationGuard guard;
  for (float elevation : {-10.f, -8.f, -6.f, -4.f, -2.f, 0.f, 2.f, 5.f, 10.f, 30.f, 60.f, 90.f}) {
    Scene s = default_scene();  // cumulus over the ocean
    s.sun.elevation_deg = elevation;
    s.camera.pitch_deg = 15;
    const Hdr img = render_hdr(s, 64, 36);
    double sum = 0;
    bool finite = true;
    for (glm::vec3 c : img.pixels) {
      finite = finite && std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) &&
               c.r >= 0 && c.g >= 0 && c.b >= 0;
      sum += luminance(c);
    }
    EXPECT_TRUE(finite) << "sun at " << elevation;
    // Not black: after the auto-exposure the frame's mean stays well above the 8-bit floor
    // (0.01 linear is about 25 of 255 in sRGB before the curve).
    EXPECT_GT(sum / img.pixels.size(), 0.01) << "sun at " << elevation;
    if (elevation > -6.0f) {
      // Overhead: 30 degrees from the zenith, away from the sun (with the sun at 90 degrees the
      // zenith itself is the sun's glow).
      Scene clear = clear_sky(elevation);
      clear.camera.pitch_deg = 60;
      clear.camera.yaw_deg = clear.sun.azimuth_deg + 180;
      const glm::vec3 z = render_hdr(clear, 32, 18).at(16, 9);
      EXPECT_GT(z.b, z.r) << "zenith not blue with the sun at " << elevation;
      EXPECT_GT(z.b, z.g) << "zenith not blue with the sun at " << elevation;
    }
  }
}

TEST(Atmosphere, ZenithIsBlueNotBlackThreeDegreesBelowTheHorizon) {
  ValidationGuard guard;
  const glm::vec3 z = zenith(-3);
  EXPECT_GT(z.b, 1.2f * z.r);
  EXPECT_GT(z.b, 1e-4f);
}

TEST(Atmosphere, HorizonOutshinesTheZenithAtNoon) {
  ValidationGuard guard;
  Scene s = clear_sky(70);
  s.sun.azimuth_deg = 90;  // looking north, the sun to the east: no forward-scattering glow
  s.camera.pitch_deg = 0;
  s.camera.yaw_deg = 0;
  const Hdr img = render_hdr(s, 32, 18);
  const glm::vec3 horizon = img.at(16, 8);  // just above the horizon
  EXPECT_GT(luminance(horizon), 1.1 * luminance(zenith(70)));
}

// Where the brightest pixel is, and how it compares with the median.
struct Peak {
  uint32_t x, y;
  double value, median;
};
Peak brightest(const Hdr& img) {
  Peak p{0, 0, -1, 0};
  std::vector<double> all;
  for (uint32_t y = 0; y < img.h; ++y)
    for (uint32_t x = 0; x < img.w; ++x) {
      const double l = luminance(img.at(x, y));
      all.push_back(l);
      if (l > p.value) p = {x, y, l, 0};
    }
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  p.median = all[all.size() / 2];
  return p;
}

// Looking straight at the sun, 20 degrees up, with a narrow field of view.
Scene facing_sun() {
  Scene s = default_scene();
  s.sun.elevation_deg = 20;
  s.sun.azimuth_deg = 40;
  s.camera.yaw_deg = 40;
  s.camera.pitch_deg = 20;
  s.camera.fov_deg = 20;
  s.god_rays.enabled = false;
  return s;
}

TEST(Atmosphere, SunDiscIsTheBrightestSpotOfAClearSky) {
  ValidationGuard guard;
  Scene s = facing_sun();
  s.clouds.coverage = 0;
  const Peak p = brightest(render_hdr(s, 64, 36));
  EXPECT_NEAR(p.x, 32, 2);
  EXPECT_NEAR(p.y, 18, 2);
  EXPECT_GT(p.value, 50 * p.median);
}

TEST(Atmosphere, FullOvercastHidesTheSunDisc) {
  ValidationGuard guard;
  Scene s = facing_sun();
  s.clouds.coverage = 2;
  s.weather.coverage_bias = 1;
  s.weather.type_bias = -1;  // a stratus deck
  const Hdr img = render_hdr(s, 64, 36);
  const Peak p = brightest(img);
  const double centre = luminance(img.at(32, 18));
  // No white dot: the sun's direction is no brighter than the deck around it.
  EXPECT_LT(centre, 3 * p.median);
  EXPECT_LT(p.value, 10 * p.median);
}

TEST(Atmosphere, LutsAreBakedAgainOnlyWhenTheAtmosphereChanges) {
  ValidationGuard guard;
  Renderer& r = testing::hdr_renderer();
  Scene s = clear_sky(20);
  render_hdr(s, 16, 9);
  const uint32_t transmittance = r.store().productions("transmittance lut");
  const uint32_t multiscatter = r.store().productions("multiscatter lut");
  ASSERT_GE(transmittance, 1u);
  s.sun.elevation_deg = 5;  // the sun and the camera change only the per-frame passes
  s.camera.altitude_m = 2000;
  render_hdr(s, 16, 9, 2);
  EXPECT_EQ(r.store().productions("transmittance lut"), transmittance);
  EXPECT_EQ(r.store().productions("multiscatter lut"), multiscatter);
  const Hdr before = render_hdr(s, 16, 9);
  s.sky.turbidity = 4;
  const Hdr hazy = render_hdr(s, 16, 9);
  EXPECT_EQ(r.store().productions("transmittance lut"), transmittance + 1);
  EXPECT_EQ(r.store().productions("multiscatter lut"), multiscatter + 1);
  EXPECT_NE(before.pixels, hazy.pixels);
}

// sky.model: the Perez/Preetham sky and the atmosphere's both give a finite, lit, blue-topped sky
// of the same view, and they differ.
TEST(Atmosphere, PreethamAndAtmosphereSkiesAreBothFiniteLitAndDifferent) {
  ValidationGuard guard;
  Scene s = clear_sky(30);
  s.camera.pitch_deg = 30;
  const Hdr atmosphere = render_hdr(s, 32, 18);
  s.sky.model = "preetham";
  const Hdr preetham = render_hdr(s, 32, 18);
  double differ = 0;
  for (const Hdr* img : {&atmosphere, &preetham}) {
    double sum = 0;
    for (const glm::vec3& p : img->pixels) {
      ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
      sum += luminance(p);
    }
    EXPECT_GT(sum / double(img->pixels.size()), 0.05)
        << (img == &preetham ? "preetham" : "atmosphere");
    const glm::vec3 top = img->at(16, 1);
    EXPECT_GT(top.b, top.r) << (img == &preetham ? "preetham" : "atmosphere") << " sky not blue";
  }
  for (size_t i = 0; i < atmosphere.pixels.size(); ++i)
    differ += std::abs(luminance(atmosphere.pixels[i]) - luminance(preetham.pixels[i]));
  EXPECT_GT(differ / double(atmosphere.pixels.size()), 0.01);
}

// A live scene (the demo's) whose sky.* keys differ from the scene the graph was built from: the
// frame's shaders read the atmosphere the LUTs were baked and keyed with, so the picture is the
// built scene's (before, the per-frame passes read the live atmosphere against the built one's
// LUTs, a mismatch until the next rebuild).
TEST(Atmosphere, LiveSkyEditReadsTheAtmosphereTheLutsWereBakedWith) {
  ValidationGuard guard;
  Scene s = clear_sky(12);
  s.temporal.enabled = false;
  auto live = std::make_shared<Scene>(s);
  live->sky.turbidity = 6;
  live->sky.ozone = 0.2f;
  auto render = [&](std::shared_ptr<const Scene> with) {
    return testing::hdr_renderer()
        .render({.frame = {.scene = s, .width = 16, .height = 9, .live = with},
                 .frames = 1,
                 .output = FrameOutput::Hdr})
        .hdr;
  };
  EXPECT_EQ(render(live), render(nullptr));
}

}  // namespace
}  // namespace nimbus
