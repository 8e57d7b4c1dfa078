// The cloud model's math on the CPU: the same functions the shaders compile (cloud_math.h).
#include <gtest/gtest.h>

#include <cmath>

#include "shared/cloud_math.h"

namespace nimbus::gpu {
namespace {

TEST(CloudMath, RemapMapsRangesLinearly) {
  EXPECT_FLOAT_EQ(remap(0.5f, 0.0f, 1.0f, 10.0f, 20.0f), 15.0f);
  EXPECT_FLOAT_EQ(remap(2.0f, 1.0f, 3.0f, 0.0f, 1.0f), 0.5f);
  EXPECT_FLOAT_EQ(remap(0.0f, -1.0f, 1.0f, 1.0f, 0.0f), 0.5f);  // reversed target range
  EXPECT_FLOAT_EQ(remap(4.0f, 1.0f, 3.0f, 0.0f, 1.0f), 1.5f);   // no clamping
}

// Integral of p(cos theta) over the sphere = 2 pi * integral over cos theta in [-1, 1].
double integrate_over_sphere(float g) {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    double mu = -1.0 + (i + 0.5) * 2.0 / n;
    sum += henyey_greenstein(static_cast<float>(mu), g) * (2.0 / n);
  }
  return 2.0 * k_pi * sum;
}

TEST(CloudMath, HenyeyGreensteinIntegratesToOneOverTheSphere) {
  for (float g : {0.0f, 0.3f, 0.6f, 0.85f, -0.5f})
    EXPECT_NEAR(integrate_over_sphere(g), 1.0, 2e-3) << g;
  // Forward scattering peaks forward.
  EXPECT_GT(henyey_greenstein(1.0f, 0.6f), henyey_greenstein(-1.0f, 0.6f));
  EXPECT_NEAR(henyey_greenstein(0.3f, 0.0f), 1.0 / (4.0 * k_pi), 1e-7);
}

TEST(CloudMath, SilverLiningLobeOnlyAddsLight) {
  for (float mu = -1.0f; mu <= 1.0f; mu += 0.1f)
    EXPECT_GE(cloud_phase(mu, 0.6f, 0.7f, 0.1f), henyey_greenstein(mu, 0.6f));
  EXPECT_GT(cloud_phase(0.999f, 0.2f, 1.0f, 0.05f), 10.0f * henyey_greenstein(0.999f, 0.2f));
}

TEST(CloudMath, HaltonValues) {
  EXPECT_FLOAT_EQ(halton(1, 2), 0.5f);
  EXPECT_FLOAT_EQ(halton(2, 2), 0.25f);
  EXPECT_FLOAT_EQ(halton(3, 2), 0.75f);
  EXPECT_FLOAT_EQ(halton(4, 2), 0.125f);
  EXPECT_FLOAT_EQ(halton(1, 3), 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(halton(2, 3), 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(halton(3, 3), 1.0f / 9.0f);
  EXPECT_FLOAT_EQ(halton(0, 2), 0.0f);
}

constexpr float kBottom = 1500.0f, kTop = 4500.0f;

TEST(CloudMath, ShellFromBelowStartsAtTheBottomAndEndsAtTheTop) {
  vec2 up = shell_interval(0.0f, 1.0f, kBottom, kTop);
  EXPECT_NEAR(up.x, 1500.0f, 0.5f);
  EXPECT_NEAR(up.y, 4500.0f, 0.5f);
  // 30 degrees up: longer than the straight path, shorter than the flat-earth one.
  vec2 slant = shell_interval(0.0f, 0.5f, kBottom, kTop);
  EXPECT_GT(slant.x, 1500.0f * 1.9f);
  EXPECT_LT(slant.x, 1500.0f / 0.5f + 1.0f);
  // Looking down from the ground: no clouds.
  vec2 down = shell_interval(10.0f, -0.2f, kBottom, kTop);
  EXPECT_GE(down.x, down.y);
}

TEST(CloudMath, ShellFromInsideStartsAtTheCamera) {
  vec2 up = shell_interval(3000.0f, 1.0f, kBottom, kTop);
  EXPECT_FLOAT_EQ(up.x, 0.0f);
  EXPECT_NEAR(up.y, 1500.0f, 0.5f);
  vec2 down = shell_interval(3000.0f, -1.0f, kBottom, kTop);
  EXPECT_NEAR(down.y, 1500.0f, 0.5f);  // to the bottom of the shell, not the ground
}

TEST(CloudMath, ShellFromAboveEntersThroughTheTop) {
  vec2 down = shell_interval(6000.0f, -1.0f, kBottom, kTop);
  EXPECT_NEAR(down.x, 1500.0f, 0.5f);
  EXPECT_NEAR(down.y, 4500.0f, 0.5f);
  vec2 up = shell_interval(6000.0f, 1.0f, kBottom, kTop);
  EXPECT_GE(up.x, up.y);  // looking away from the shell
}

TEST(CloudMath, GrazingRaysCrossTheShellAtTheHorizon) {
  // Horizontal from the ground: the ray still rises through the shell because the earth curves
  // away; sqrt(2 R h) is the flat-earth approximation of the distance.
  vec2 flat = shell_interval(0.0f, 0.0f, kBottom, kTop);
  EXPECT_NEAR(flat.x, std::sqrt(2.0f * k_earth_radius_m * kBottom), 500.0f);
  EXPECT_NEAR(flat.y, std::sqrt(2.0f * k_earth_radius_m * kTop), 500.0f);
  // From inside, a ray just grazing the bottom sphere: it misses the bottom and leaves at the top.
  float r = k_earth_radius_m;
  float a = 2000.0f;
  float grazing = -std::sqrt(1.0f - ((r + kBottom) / (r + a)) * ((r + kBottom) / (r + a))) + 1e-4f;
  vec2 g = shell_interval(a, grazing, kBottom, kTop);
  EXPECT_FLOAT_EQ(g.x, 0.0f);
  EXPECT_GT(g.y, 100000.0f);
}

TEST(CloudMath, HeightGradientVanishesAtShellBottomAndTop) {
  for (float type : {0.0f, 0.5f, 1.0f}) {
    EXPECT_FLOAT_EQ(height_gradient(0.0f, type), 0.0f) << type;
    EXPECT_FLOAT_EQ(height_gradient(1.0f, type), 0.0f) << type;
  }
  // Stratus is thin and low; cumulus reaches high.
  EXPECT_GT(height_gradient(0.08f, 0.0f), 0.5f);
  EXPECT_FLOAT_EQ(height_gradient(0.5f, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(height_gradient(0.5f, 1.0f), 1.0f);
}

// One octave is single scattering alone: Beer (with its soft term), powder, the dual-lobe phase.
TEST(CloudMath, OneOctaveIsSingleScattering) {
  for (float tau : {0.0f, 0.1f, 1.0f, 4.0f, 20.0f})
    for (float mu : {-1.0f, -0.3f, 0.5f, 0.8f, 0.99f}) {
      const float phase = cloud_phase(mu, 0.6f, 0.7f, 0.1f);
      const float single = light_attenuation(tau, mu, 1.0f) * powder(tau, 0.6f) * phase;
      EXPECT_EQ(
          octave_scattering(tau, mu, phase, 0.6f, 1.0f, 0.6f, 0.7f, 0.1f, 1.0f, 0.5f, 0.5f, 0.5f),
          single)
          << tau << " " << mu;
    }
}

// Energy: with a <= b every octave i adds at most b^i of the single-octave light at the cloud's
// edge, so the sum never exceeds the single octave at zero depth times the geometric series
// (1 - b^N) / (1 - b); more octaves never darken, and deeper samples never get more light.
TEST(CloudMath, OctaveSumStaysUnderTheGeometricBound) {
  const float g = 0.6f, mu = -0.2f;  // c = 1: every octave has octave 0's phase
  const float phase = cloud_phase(mu, g, 0.0f, 0.1f);
  for (float b : {0.25f, 0.5f, 0.8f})
    for (float a : {0.1f * b, 0.5f * b, b}) {
      float previous_n = 0.0f;
      for (int n = 1; n <= 8; ++n) {
        const float bound =
            light_attenuation(0.0f, mu, 1.0f) * phase * (1.0f - std::pow(b, float(n))) / (1.0f - b);
        float previous_tau = INFINITY;
        for (float tau = 0.0f; tau <= 40.0f; tau += 0.25f) {
          const float sum =
              octave_scattering(tau, mu, phase, 0.0f, 1.0f, g, 0.0f, 0.1f, float(n), a, b, 1.0f);
          EXPECT_LE(sum, bound * 1.0001f) << "a " << a << " b " << b << " n " << n;
          EXPECT_LE(sum, previous_tau) << "tau " << tau;
          previous_tau = sum;
        }
        const float at_depth =
            octave_scattering(5.0f, mu, phase, 0.0f, 1.0f, g, 0.0f, 0.1f, float(n), a, b, 1.0f);
        EXPECT_GE(at_depth, previous_n) << n;
        previous_n = at_depth;
      }
    }
  // Deep inside (tau 10) eight octaves carry far more light than one: the point of them.
  const float one =
      octave_scattering(10.0f, mu, phase, 0.0f, 1.0f, g, 0.0f, 0.1f, 1.0f, 0.25f, 0.5f, 1.0f);
  const float eight =
      octave_scattering(10.0f, mu, phase, 0.0f, 1.0f, g, 0.0f, 0.1f, 8.0f, 0.25f, 0.5f, 1.0f);
  EXPECT_GT(eight, 3.0f * one);
}

// Lower eccentricity for higher octaves: with c = 0 octave 1 is isotropic, so backscattered
// light gains more from it than forward-scattered light does.
TEST(CloudMath, OctaveEccentricityMakesHigherOctavesIsotropic) {
  auto extra = [](float mu, float c) {
    const float phase = cloud_phase(mu, 0.6f, 0.0f, 0.1f);
    return octave_scattering(2.0f, mu, phase, 0.0f, 1.0f, 0.6f, 0.0f, 0.1f, 2.0f, 0.5f, 0.5f, c) -
           octave_scattering(2.0f, mu, phase, 0.0f, 1.0f, 0.6f, 0.0f, 0.1f, 1.0f, 0.5f, 0.5f, c);
  };
  EXPECT_NEAR(extra(-1.0f, 0.0f), extra(1.0f, 0.0f), 1e-6f);
  EXPECT_NEAR(extra(-1.0f, 0.0f) / 0.5f / std::exp(-1.0f), 1.0f / (4.0f * k_pi), 1e-5f);
  EXPECT_GT(extra(1.0f, 1.0f), 10.0f * extra(-1.0f, 1.0f));
}

TEST(CloudMath, CoverageZeroMeansNoCloud) {
  vec4 noise(0.9f, 0.8f, 0.7f, 0.6f);
  EXPECT_EQ(base_density(noise, 0.3f, 1.0f, 0.0f), 0.0f);
  EXPECT_GT(base_density(noise, 0.3f, 1.0f, 1.0f), 0.5f);
  float base = base_density(noise, 0.3f, 1.0f, 0.8f);
  EXPECT_LE(eroded_density(base, vec3(0.9f), 0.3f, 1.0f), base);  // erosion only removes
  EXPECT_FLOAT_EQ(eroded_density(base, vec3(0.9f), 0.3f, 0.0f), base);
}

TEST(CloudMath, LightAttenuationAndPowder) {
  EXPECT_FLOAT_EQ(light_attenuation(0.0f, 0.0f, 1.0f), 1.0f);
  EXPECT_GT(light_attenuation(4.0f, 0.0f, 1.0f), std::exp(-4.0f));  // multiple-scattering floor
  EXPECT_LT(light_attenuation(4.0f, 1.0f, 1.0f), light_attenuation(4.0f, 0.0f, 1.0f));
  // light.soft_beer 0: Beer's law alone; in between, never below it.
  for (float tau : {0.0f, 0.5f, 4.0f, 20.0f}) {
    EXPECT_FLOAT_EQ(light_attenuation(tau, 0.0f, 0.0f), std::exp(-tau));
    EXPECT_GE(light_attenuation(tau, 0.0f, 0.5f), std::exp(-tau));
    EXPECT_LE(light_attenuation(tau, 0.0f, 0.5f), light_attenuation(tau, 0.0f, 1.0f));
  }
  EXPECT_GT(light_attenuation(4.0f, 0.0f, 0.5f), std::exp(-4.0f));
  EXPECT_FLOAT_EQ(powder(0.0f, 1.0f), 0.0f);  // dark edges at full strength
  EXPECT_FLOAT_EQ(powder(0.0f, 0.0f), 1.0f);
}

TEST(CloudMath, SunlightReddensAtLowSun) {
  vec3 high = atmosphere_transmittance(1.0f);
  vec3 low = atmosphere_transmittance(0.05f);
  EXPECT_GT(high.b / high.r, low.b / low.r * 2.0f);
  EXPECT_GT(high.r, low.r);
  EXPECT_TRUE(std::isfinite(air_mass(-0.1f)));
}

// The cloud density samples the noise at world - offset (cloud_density.glsl): a feature moves
// downwind. The cirrus must drift the same way, twice as fast.
TEST(CloudMath, CirrusDriftsDownwindAtTwiceTheCloudsSpeed) {
  const vec2 downwind = normalize(vec2(1.0f, 0.5f));
  const vec2 offset = downwind * 300.0f;  // the clouds below have moved 300 m downwind
  const vec2 start(1234.0f, -567.0f);
  const vec2 then = cirrus_uv(start, vec2(0.0f), downwind, 1e-4f);
  const vec2 now = cirrus_uv(start + offset * 2.0f, offset, downwind, 1e-4f);
  EXPECT_NEAR(now.x, then.x, 1e-5f);
  EXPECT_NEAR(now.y, then.y, 1e-5f);
  // Upwind (the old sign) it is somewhere else.
  const vec2 upwind = cirrus_uv(start - offset * 2.0f, offset, downwind, 1e-4f);
  EXPECT_GT(std::abs(upwind.x - then.x), 0.01f);
}

TEST(CloudMath, CirrusIsSeenOnlyFromBelowItsLayer) {
  EXPECT_NEAR(cirrus_distance(0.0f, 1.0f, 9000.0f), 9000.0f, 1.0f);  // straight up from the ground
  EXPECT_GT(cirrus_distance(500.0f, 0.05f, 9000.0f), 9000.0f);       // low rays reach it far off
  EXPECT_LT(cirrus_distance(0.0f, -0.1f, 9000.0f), 0.0f);            // looking down
  EXPECT_LT(cirrus_distance(10000.0f, 0.5f, 9000.0f), 0.0f);         // above it: behind the camera
  EXPECT_LT(cirrus_distance(10000.0f, -0.5f, 9000.0f), 0.0f);        // above it, looking down
}

}  // namespace
}  // namespace nimbus::gpu
