// The Perez/Preetham analytic daylight sky (Preetham, Shirley, Smits 1999, "A Practical Analytic
// Model for Daylight", appendix A.2), for sky.model = preetham: the Perez distribution of
// luminance Y and chromaticity x, y over the sky, its five coefficients linear in turbidity T,
// scaled by the zenith's values, then CIE xyY to linear sRGB. Shared by sky.comp and the CPU tests
// (portable.h). Angles in radians: theta the view's zenith angle, gamma its angle to the sun,
// theta_s the sun's zenith angle.
#ifndef NIMBUS_PREETHAM_H
#define NIMBUS_PREETHAM_H
#include "shared/portable.h"

#ifdef __cplusplus
namespace nimbus::gpu {
#endif

// Perez et al. 1993: F(theta, gamma) = (1 + A e^(B / cos theta)) (1 + C e^(D gamma) + E cos^2 gamma).
// ab = (A, B), cde = (C, D, E).
NIMBUS_FN float perez(vec2 ab, vec3 cde, float cos_theta, float gamma) {
  float cos_gamma = cos(gamma);
  return (1.0f + ab.x * exp(ab.y / max(cos_theta, 0.01f))) *
         (1.0f + cde.x * exp(cde.y * gamma) + cde.z * cos_gamma * cos_gamma);
}

// The distribution coefficients A..E of Y, x and y at turbidity t (the paper's matrices): ab[i]
// and cde[i] for i = 0 (Y), 1 (x), 2 (y), returned one channel at a time.
NIMBUS_FN vec2 preetham_ab(int channel, float t) {
  if (channel == 0) return vec2(0.1787f * t - 1.4630f, -0.3554f * t + 0.4275f);
  if (channel == 1) return vec2(-0.0193f * t - 0.2592f, -0.0665f * t + 0.0008f);
  return vec2(-0.0167f * t - 0.2608f, -0.0950f * t + 0.0092f);
}
NIMBUS_FN vec3 preetham_cde(int channel, float t) {
  if (channel == 0) return vec3(-0.0227f * t + 5.3251f, 0.1206f * t - 2.5771f, -0.0670f * t + 0.3703f);
  if (channel == 1) return vec3(-0.0004f * t + 0.2125f, -0.0641f * t - 0.8989f, -0.0033f * t + 0.0452f);
  return vec3(-0.0079f * t + 0.2102f, -0.0441f * t - 1.6537f, -0.0109f * t + 0.0529f);
}

// The zenith's luminance (kcd/m^2) and chromaticity: (x_z, y_z, Y_z).
NIMBUS_FN vec3 preetham_zenith(float t, float theta_s) {
  float chi = (4.0f / 9.0f - t / 120.0f) * (3.14159265f - 2.0f * theta_s);
  float luminance = (4.0453f * t - 4.9710f) * tan(chi) - 0.2155f * t + 2.4192f;
  float th = theta_s, th2 = th * th, th3 = th2 * th, t2 = t * t;
  float x = t2 * (0.00166f * th3 - 0.00375f * th2 + 0.00209f * th) +
            t * (-0.02903f * th3 + 0.06377f * th2 - 0.03202f * th + 0.00394f) +
            (0.11693f * th3 - 0.21196f * th2 + 0.06052f * th + 0.25886f);
  float y = t2 * (0.00275f * th3 - 0.00610f * th2 + 0.00317f * th) +
            t * (-0.04214f * th3 + 0.08970f * th2 - 0.04153f * th + 0.00516f) +
            (0.15346f * th3 - 0.26756f * th2 + 0.06670f * th + 0.26688f);
  return vec3(x, y, luminance);
}

// The sky toward (theta, gamma) for the sun at theta_s: (x, y, Y), Y in kcd/m^2. The sun's
// zenith angle is held at or above the horizon (the model ends there); the caller fades the sky
// out below it. Y is kept >= 0.
// Turbidity is held in [2, 10], the range the fit covers: below about 1.9 the luminance's
// distribution turns negative toward the zenith (1 + A e^B < 0).
NIMBUS_FN vec3 preetham_xyY(float t, float theta_s, float cos_theta, float gamma) {
  t = clamp(t, 2.0f, 10.0f);
  theta_s = min(theta_s, 1.5707963f);
  vec3 zenith = preetham_zenith(t, theta_s);
  vec3 result = vec3(0.0f);
  for (int c = 0; c < 3; ++c) {
    float ratio = perez(preetham_ab(c, t), preetham_cde(c, t), cos_theta, gamma) /
                  perez(preetham_ab(c, t), preetham_cde(c, t), 1.0f, theta_s);
    if (c == 0) result.z = max(zenith.z * ratio, 0.0f);
    if (c == 1) result.x = zenith.x * ratio;
    if (c == 2) result.y = zenith.y * ratio;
  }
  return result;
}

// CIE xyY to linear sRGB (Rec. 709 primaries, D65), in Y's units.
NIMBUS_FN vec3 xyY_to_linear_srgb(vec3 xyY) {
  float y = max(xyY.y, 1e-4f);
  vec3 xyz = vec3(xyY.x / y * xyY.z, xyY.z, (1.0f - xyY.x - xyY.y) / y * xyY.z);
  return vec3(3.2406f * xyz.x - 1.5372f * xyz.y - 0.4986f * xyz.z,
              -0.9689f * xyz.x + 1.8758f * xyz.y + 0.0415f * xyz.z,
              0.0557f * xyz.x - 0.2040f * xyz.y + 1.0570f * xyz.z);
}

// Scene units per kcd/m^2 of Preetham luminance per unit of sun.intensity: chosen so that the
// zenith with the sun 30 degrees up at turbidity 2.5 is near the atmosphere model's there.
NIMBUS_CONST float k_preetham_scale = 0.0035f;

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
