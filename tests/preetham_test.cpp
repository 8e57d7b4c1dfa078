// The Perez/Preetham daylight sky (shared/preetham.h, sky.model = preetham) against values
// computed by hand from the paper's formulas (Preetham, Shirley, Smits 1999, appendix A.2) in
// double precision, separately from this code: turbidity 3, the sun 60 degrees from the zenith,
// a view 45 degrees from the zenith and 40 degrees from the sun.
#include <gtest/gtest.h>

#include <cmath>

#include "shared/preetham.h"

namespace nimbus::gpu {
namespace {

constexpr float k_deg = 3.14159265f / 180.0f;

TEST(Preetham, ZenithLuminanceAndChromaticityAreThePapersFormulas) {
  const vec3 z = preetham_zenith(3.0f, 60.0f * k_deg);
  EXPECT_NEAR(z.z, 5.139156f, 1e-4f);  // Y_z, kcd/m^2
  EXPECT_NEAR(z.x, 0.244929f, 1e-5f);
  EXPECT_NEAR(z.y, 0.252573f, 1e-5f);
}

TEST(Preetham, SkyTowardAViewIsThePerezDistributionScaledByTheZenith) {
  const vec3 sky = preetham_xyY(3.0f, 60.0f * k_deg, std::cos(45.0f * k_deg), 40.0f * k_deg);
  EXPECT_NEAR(sky.x, 0.261815f, 1e-5f);
  EXPECT_NEAR(sky.y, 0.268989f, 1e-5f);
  EXPECT_NEAR(sky.z, 8.944207f, 2e-3f);
  // Looking at the zenith gives the zenith's own values (the distribution's ratio is 1 there).
  const vec3 zenith = preetham_xyY(3.0f, 60.0f * k_deg, 1.0f, 60.0f * k_deg);
  EXPECT_NEAR(zenith.z, 5.139156f, 1e-4f);
  EXPECT_NEAR(zenith.x, 0.244929f, 1e-5f);
}

TEST(Preetham, XyYToLinearSrgbIsTheRec709Matrix) {
  const vec3 rgb = xyY_to_linear_srgb(vec3(0.261815f, 0.268989f, 8.944207f));
  EXPECT_NEAR(rgb.r, 6.683726f, 2e-3f);
  EXPECT_NEAR(rgb.g, 8.990084f, 2e-3f);
  EXPECT_NEAR(rgb.b, 15.150837f, 2e-3f);
  // D65 white (x 0.3127, y 0.3290) is equal R, G and B.
  const vec3 white = xyY_to_linear_srgb(vec3(0.3127f, 0.3290f, 1.0f));
  EXPECT_NEAR(white.r, 1.0f, 2e-3f);
  EXPECT_NEAR(white.g, 1.0f, 2e-3f);
  EXPECT_NEAR(white.b, 1.0f, 2e-3f);
}

TEST(Preetham, HazierSkiesAreBrighterAndLessBlue) {
  const float theta_s = 50.0f * k_deg, cos_view = std::cos(30.0f * k_deg), gamma = 80.0f * k_deg;
  const vec3 clear = preetham_xyY(2.0f, theta_s, cos_view, gamma);
  const vec3 hazy = preetham_xyY(8.0f, theta_s, cos_view, gamma);
  EXPECT_GT(hazy.z, clear.z);
  EXPECT_GT(hazy.x + hazy.y, clear.x + clear.y);  // chromaticity toward white
  // Below the fit's range the turbidity is held at 2: finite, positive.
  const vec3 thin = preetham_xyY(1.0f, theta_s, cos_view, gamma);
  EXPECT_EQ(thin.z, clear.z);
  EXPECT_GT(thin.z, 0.0f);
}

}  // namespace
}  // namespace nimbus::gpu
