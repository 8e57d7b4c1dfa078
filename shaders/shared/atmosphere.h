// The physically based atmosphere's maths, shared by the LUT shaders and the CPU tests (see
// portable.h): density profiles of air (Rayleigh), aerosols (Mie) and ozone, ray distances in the
// spherical shell, the look-up-table parameterisations and a numeric optical depth. After the
// approach of Hillaire, "A Scalable and Production Ready Sky and Atmosphere Rendering Technique"
// (EGSR 2020), with the transmittance mapping of Bruneton's 2017 model. Units: kilometres (float
// keeps ~0.5 m at the planet's radius); positions relative to the planet's centre.
#ifndef NIMBUS_ATMOSPHERE_H
#define NIMBUS_ATMOSPHERE_H

#include "shared/cloud_math.h"
#include "shared/gpu_params.h"

#ifdef __cplusplus
namespace nimbus::gpu {
#endif

// Earth defaults (Hillaire 2020, table 1; Bruneton 2017). Scattering per km at sea level.
NIMBUS_CONST vec3 k_rayleigh_scattering_km = vec3(5.802e-3f, 13.558e-3f, 33.1e-3f);
NIMBUS_CONST float k_rayleigh_scale_km = 8.0f;
NIMBUS_CONST float k_mie_scale_km = 1.2f;
NIMBUS_CONST float k_mie_albedo = 0.9f;  // scattering / extinction of the aerosols
NIMBUS_CONST float k_mie_g = 0.8f;
NIMBUS_CONST vec3 k_ozone_absorption_km = vec3(0.650e-3f, 1.881e-3f, 0.085e-3f);
NIMBUS_CONST float k_ozone_peak_km = 25.0f;       // tent profile: 1 at 25 km ...
NIMBUS_CONST float k_ozone_half_width_km = 15.0f;  // ... 0 at 10 km and 40 km
NIMBUS_CONST float k_atmosphere_height_km = 100.0f;

// Auto-exposure (tonemap.auto_exposure): a sky whose mean radiance above the cloud layer, per
// unit of sunlight, is below this floor (about its value with the sun 6 degrees up) has all its
// light scaled up to it, as a camera would expose a twilight; day skies are left alone.
NIMBUS_CONST float k_auto_exposure_floor = 0.012f;
NIMBUS_CONST float k_auto_exposure_max_gain = 10000.0f;  // about 13 stops

// The gain for a sky of mean luminance `sky_luminance` (per unit of sunlight).
NIMBUS_FN float auto_exposure_gain(float sky_luminance) {
  return clamp(k_auto_exposure_floor / max(sky_luminance, 1e-12f), 1.0f, k_auto_exposure_max_gain);
}

// Relative densities in [0, 1] at altitude h (km): x Rayleigh, y Mie, z ozone.
NIMBUS_FN vec3 atmosphere_densities(AtmosphereParams a, float h) {
  return vec3(exp(-h / a.rayleigh.w), exp(-h / a.mie.z),
              max(0.0f, 1.0f - abs(h - a.ozone.w) / a.shape.w));
}

// Extinction (1/km) at altitude h.
NIMBUS_FN vec3 atmosphere_extinction(AtmosphereParams a, float h) {
  vec3 d = atmosphere_densities(a, h);
  return vec3(a.rayleigh) * d.x + vec3(a.mie.x + a.mie.y) * d.y + vec3(a.ozone) * d.z;
}

// Distance from radius r, along a ray whose cosine to the local vertical is mu, to where it leaves
// the sphere of radius R >= r. Written as r^2 mu^2 + (R - r)(R + r) so float keeps it at 6371 km.
NIMBUS_FN float distance_to_sphere_exit(float r, float mu, float R) {
  float disc = r * r * mu * mu + (R - r) * (R + r);
  return max(0.0f, -r * mu + sqrt(max(disc, 0.0f)));
}

// Distance to the ground sphere (radius Rg <= r) along the ray, or -1 when the ray misses it.
NIMBUS_FN float distance_to_ground(float r, float mu, float Rg) {
  float disc = r * r * mu * mu - (r - Rg) * (r + Rg);
  if (mu >= 0.0f || disc < 0.0f) return -1.0f;
  return max(0.0f, -r * mu - sqrt(disc));
}

// Radius at distance t along the ray from (r, mu).
NIMBUS_FN float radius_along(float r, float mu, float t) {
  return sqrt(max(r * r + t * t + 2.0f * r * mu * t, 0.0f));
}

// Cosine of the horizon's zenith angle seen from radius r: rays with mu below it hit the ground.
NIMBUS_FN float horizon_mu(float r, float Rg) {
  return -sqrt(max((r - Rg) * (r + Rg), 0.0f)) / r;
}

// Optical depth (per channel) from (r, mu) to the top of the atmosphere, numerically: `steps`
// midpoint samples spaced quadratically (dense near the start, where an upward ray meets the
// densest air). Used by the transmittance LUT bake and on the CPU for the sun's colour.
NIMBUS_FN vec3 optical_depth_to_top(AtmosphereParams a, float r, float mu, int steps) {
  float length_km = distance_to_sphere_exit(r, mu, a.shape.y);
  vec3 depth = vec3(0.0f);
  float n = float(steps);
  for (int i = 0; i < steps; ++i) {
    float t0 = length_km * (float(i) / n) * (float(i) / n);
    float t1 = length_km * (float(i + 1) / n) * (float(i + 1) / n);
    float h = radius_along(r, mu, 0.5f * (t0 + t1)) - a.shape.x;
    depth += atmosphere_extinction(a, max(h, 0.0f)) * (t1 - t0);
  }
  return depth;
}

// ---- look-up-table coordinates ---------------------------------------------------------------
// A unit coordinate x in [0, 1] maps to texel centres: x = 0 is the first texel's centre, 1 the
// last's, so bilinear lookups never blend across the table's edges.
NIMBUS_FN float lut_texcoord(float x, float size) { return (saturate(x) * (size - 1.0f) + 0.5f) / size; }
NIMBUS_FN float lut_unit(float texcoord, float size) {
  return saturate((texcoord * size - 0.5f) / (size - 1.0f));
}

// Transmittance LUT (Bruneton 2017, section 4): x from the distance to the top between its
// shortest (straight up) and longest (grazing the ground), y from the distance to the horizon.
// Only rays that do not hit the ground are stored.
NIMBUS_FN vec2 transmittance_lut_unit(AtmosphereParams a, float r, float mu) {
  float Rg = a.shape.x, Rt = a.shape.y;
  float H = sqrt((Rt - Rg) * (Rt + Rg));
  float rho = sqrt(max((r - Rg) * (r + Rg), 0.0f));
  float d = distance_to_sphere_exit(r, mu, Rt);
  float d_min = Rt - r, d_max = rho + H;
  return vec2(saturate((d - d_min) / max(d_max - d_min, 1e-6f)), saturate(rho / H));
}

// Its inverse: (r, mu) of a unit coordinate.
NIMBUS_FN vec2 transmittance_lut_r_mu(AtmosphereParams a, vec2 unit) {
  float Rg = a.shape.x, Rt = a.shape.y;
  float H = sqrt((Rt - Rg) * (Rt + Rg));
  float rho = H * unit.y;
  float r = sqrt(rho * rho + Rg * Rg);
  float d_min = Rt - r, d_max = rho + H;
  float d = d_min + unit.x * (d_max - d_min);
  float mu = d <= 0.0f ? 1.0f : (H * H - rho * rho - d * d) / (2.0f * r * d);
  return vec2(r, clamp(mu, -1.0f, 1.0f));
}

// Multiple-scattering LUT (Hillaire 2020, section 5.5): x = sun cosine mu_s from -1 to 1, y =
// altitude from the ground to the top.
NIMBUS_FN vec2 multiscatter_lut_unit(AtmosphereParams a, float r, float mu_s) {
  return vec2(saturate(mu_s * 0.5f + 0.5f), saturate((r - a.shape.x) / (a.shape.y - a.shape.x)));
}

// Sky-view LUT: x = azimuth from the sun, 0 to pi, squared toward the sun (x = sqrt(phi / pi));
// y = zenith angle, the horizon at y = 0.5 and rows crowded toward it from both sides (the
// squares below), the zenith at 0 and the nadir at 1. `horizon_zenith` is the horizon's zenith
// angle seen from the camera (a little over pi/2 above the ground).
NIMBUS_FN vec2 sky_view_unit(float zenith, float azimuth, float horizon_zenith) {
  float x = sqrt(saturate(azimuth / k_pi));
  float y;
  if (zenith < horizon_zenith) {
    y = 0.5f * (1.0f - sqrt(saturate(1.0f - zenith / horizon_zenith)));
  } else {
    y = 0.5f + 0.5f * sqrt(saturate((zenith - horizon_zenith) / (k_pi - horizon_zenith)));
  }
  return vec2(x, y);
}

// Its inverse: (zenith angle, azimuth from the sun).
NIMBUS_FN vec2 sky_view_angles(vec2 unit, float horizon_zenith) {
  float azimuth = k_pi * unit.x * unit.x;
  float zenith;
  if (unit.y < 0.5f) {
    float c = 1.0f - 2.0f * unit.y;
    zenith = horizon_zenith * (1.0f - c * c);
  } else {
    float c = 2.0f * unit.y - 1.0f;
    zenith = horizon_zenith + (k_pi - horizon_zenith) * c * c;
  }
  return vec2(zenith, azimuth);
}

// Aerial-perspective froxels: slice w in [0, 1] of the camera frustum lies at distance
// max_distance * w^2 (fine slices near the camera, where the fog changes fastest).
NIMBUS_FN float aerial_slice_distance(float w, float max_distance) { return max_distance * w * w; }
NIMBUS_FN float aerial_slice_unit(float distance, float max_distance) {
  return sqrt(saturate(distance / max_distance));
}

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
