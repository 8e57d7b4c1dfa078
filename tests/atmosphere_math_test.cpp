// The atmosphere's maths (shared/atmosphere.h, renderer/frame_params.cpp) against values worked
// out independently: closed-form optical depths of the density profiles, a double-precision
// numeric integration along slanted rays, the published Rayleigh optical depth of the sea-level
// atmosphere, and round trips of the LUT coordinates.
#include <gtest/gtest.h>

#include <cmath>

#include "io/scene.h"
#include "renderer/frame_params.h"
#include "shared/atmosphere.h"

namespace nimbus {
namespace {
using namespace gpu;

AtmosphereParams earth() {
  return make_atmosphere_params(default_scene());
}

// Optical depth per channel along a straight ray from altitude h0 (km) at cosine mu to the top,
// in double precision with 200 000 uniform steps, from the profiles as the model page states
// them (exponentials with 8 and 1.2 km scale heights, an ozone tent 10-40 km).
glm::dvec3 reference_depth(const AtmosphereParams& a, double h0, double mu) {
  const double Rg = a.shape.x, Rt = a.shape.y, r = Rg + h0;
  const double length = -r * mu + std::sqrt(r * r * mu * mu + Rt * Rt - r * r);
  const int n = 200000;
  glm::dvec3 depth(0.0);
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * length / n;
    const double h = std::sqrt(r * r + t * t + 2.0 * r * mu * t) - Rg;
    const double rayleigh = std::exp(-h / 8.0), mie = std::exp(-h / 1.2);
    const double ozone = std::max(0.0, 1.0 - std::abs(h - 25.0) / 15.0);
    depth += (glm::dvec3(a.rayleigh) * rayleigh + double(a.mie.x + a.mie.y) * mie +
              glm::dvec3(a.ozone) * ozone) *
             (length / n);
  }
  return depth;
}

TEST(AtmosphereMath, ZenithOpticalDepthIsTheProfilesClosedFormIntegral) {
  const AtmosphereParams a = earth();
  // Straight up from sea level: H (1 - exp(-100 / H)) per exponential, the tent's area is 15 km.
  const glm::dvec3 expected = glm::dvec3(a.rayleigh) * 8.0 * (1.0 - std::exp(-100.0 / 8.0)) +
                              double(a.mie.x + a.mie.y) * 1.2 * (1.0 - std::exp(-100.0 / 1.2)) +
                              glm::dvec3(a.ozone) * 15.0;
  const vec3 depth = optical_depth_to_top(a, a.shape.x, 1.0f, 64);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(depth[c], expected[c], 0.005 * expected[c]) << c;
  // The transmittance the LUT bake stores is exp of that.
  EXPECT_NEAR(std::exp(-depth.y), std::exp(-expected.y), 1e-3);
}

TEST(AtmosphereMath, SlantedOpticalDepthMatchesAFineNumericIntegration) {
  const AtmosphereParams a = earth();
  for (double mu : {0.5, 0.1, 0.02, 0.0}) {
    for (double h0 : {0.05, 3.0, 20.0}) {
      const glm::dvec3 expected = reference_depth(a, h0, mu);
      const vec3 depth = optical_depth_to_top(a, a.shape.x + float(h0), float(mu), 64);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(depth[c], expected[c], 0.02 * expected[c] + 1e-5)
            << "mu " << mu << " h " << h0 << " channel " << c;
    }
  }
}

TEST(AtmosphereMath, RayleighOpticalDepthAtSeaLevelIsThePublishedOne) {
  // Bucholtz (1995), US standard atmosphere: 0.0973 at 550 nm; the blue channel (440 nm) scales
  // as lambda^-4.08 from it (his fit).
  const AtmosphereParams a = earth();
  const double green = a.rayleigh.y * a.rayleigh.w;
  EXPECT_NEAR(green, 0.0973, 0.12 * 0.0973);
  EXPECT_NEAR(a.rayleigh.z / a.rayleigh.y, std::pow(550.0 / 440.0, 4.08), 0.05);
  EXPECT_NEAR(a.rayleigh.x / a.rayleigh.y, std::pow(550.0 / 680.0, 4.08), 0.05);
}

TEST(AtmosphereMath, TurbidityIsTheRatioOfTotalToRayleighOpticalDepth) {
  for (float turbidity : {1.0f, 1.6f, 3.0f, 10.0f}) {
    Scene s = default_scene();
    s.sky.turbidity = turbidity;
    const AtmosphereParams a = make_atmosphere_params(s);
    const double rayleigh = a.rayleigh.y * a.rayleigh.w, mie = (a.mie.x + a.mie.y) * a.mie.z;
    EXPECT_NEAR((rayleigh + mie) / rayleigh, turbidity, 1e-4) << turbidity;
  }
}

TEST(AtmosphereMath, TransmittanceLutCoordinatesRoundTrip) {
  const AtmosphereParams a = earth();
  for (float h : {0.0f, 0.05f, 2.0f, 30.0f, 99.0f}) {
    const float r = a.shape.x + h;
    for (float mu : {1.0f, 0.5f, 0.05f, 0.0f, -0.02f}) {
      if (mu < horizon_mu(r, a.shape.x)) continue;  // not stored: hits the ground
      const vec2 back = transmittance_lut_r_mu(a, transmittance_lut_unit(a, r, mu));
      EXPECT_NEAR(back.x, r, 0.02f) << h << " " << mu;
      EXPECT_NEAR(back.y, mu, 2e-3f) << h << " " << mu;
    }
  }
}

TEST(AtmosphereMath, SkyViewCoordinatesRoundTripAndPutTheHorizonMidway) {
  const float horizon = std::acos(horizon_mu(6371.05f, 6371.0f));
  EXPECT_GT(horizon, k_pi / 2);
  EXPECT_NEAR(sky_view_unit(horizon, 0.0f, horizon).y, 0.5f, 1e-6f);
  for (float zenith : {0.0f, 0.7f, 1.5f, horizon, 1.7f, 3.0f}) {
    for (float azimuth : {0.0f, 0.3f, 2.0f, k_pi}) {
      const vec2 back = sky_view_angles(sky_view_unit(zenith, azimuth, horizon), horizon);
      EXPECT_NEAR(back.x, zenith, 1e-3f);
      EXPECT_NEAR(back.y, azimuth, 1e-3f);
    }
  }
}

TEST(AtmosphereMath, SunlightReddensTowardTheHorizonAndIsGoneBelowIt) {
  Scene s = default_scene();
  s.sun.elevation_deg = 60;
  const glm::vec3 high = sun_radiance_at_camera(s);
  s.sun.elevation_deg = 2;
  const glm::vec3 low = sun_radiance_at_camera(s);
  s.sun.elevation_deg = -1;
  const glm::vec3 set = sun_radiance_at_camera(s);
  EXPECT_GT(high.z / high.x, 0.7f);  // exp(-(0.265 - 0.046) / sin 60) = 0.78: white-ish
  EXPECT_LT(low.z / low.x, 0.3f);    // red at 2 degrees
  EXPECT_LT(low.x, high.x);
  EXPECT_EQ(set, glm::vec3(0.0f));  // behind the planet
  EXPECT_NEAR(
      high.x,
      s.sun.intensity *
          std::exp(-optical_depth_to_top(earth(), 6371.05f, std::sin(glm::radians(60.0f)), 64).x),
      0.01f * high.x);
}

}  // namespace
}  // namespace nimbus
