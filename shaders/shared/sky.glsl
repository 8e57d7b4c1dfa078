// The sky toward a direction, from the atmosphere's LUTs (shared/atmosphere.glsl), and camera
// rays. Needs `f` (FrameParams) in scope: reads f.camera, f.sun, f.atmosphere and the sun's
// intensity.   [5.7, 7.1; Hillaire 2020]
#ifndef NIMBUS_SKY_GLSL
#define NIMBUS_SKY_GLSL
#include "shared/atmosphere.glsl"

// Camera ray through pixel centre + offset.
vec3 camera_ray(vec2 pixel, vec2 size) {
  vec2 ndc = (pixel / size) * 2.0 - 1.0;
  return normalize(f.camera.forward + ndc.x * f.camera.tan_half_fov_x * f.camera.right -
                   ndc.y * f.camera.tan_half_fov_y * f.camera.up);
}

// Sunlight above the atmosphere in scene units as the frame exposes it: sun.intensity, raised
// for a twilight sky by the auto-exposure (from the sky light above the clouds, texel 1 of the
// sky irradiance). Everything the sun lights scales with it, before any 16-bit image holds it.
float exposed_sunlight(sampler2D sky_irradiance) {
  if (f.keys.tonemap_auto_exposure == 0.0) return f.keys.sun_intensity;
  return f.keys.sun_intensity * sky_exposure_gain(sky_irradiance);
}

// The camera's radius in the atmosphere's frame (km).
float camera_radius_km() { return f.atmosphere.shape.x + max(f.camera.altitude_m, 1.0) * 1e-3; }

// Sky radiance toward `dir` (`sunlight`: exposed_sunlight()), sun disc excepted: the sky-view LUT, which holds the
// air's light and, below the horizon, the sunlit ground seen through the haze.
vec3 sky_view_radiance(sampler2D sky_view, vec3 dir, float sunlight) {
  float horizon_zenith = acos(horizon_mu(camera_radius_km(), f.atmosphere.shape.x));
  float zenith = acos(clamp(dir.y, -1.0, 1.0));
  vec2 sun_h = f.sun.direction.xz, dir_h = dir.xz;
  float ls = length(sun_h), ld = length(dir_h);
  // Straight up or down, or the sun overhead, every azimuth is the same.
  float cos_azimuth = ls > 1e-5 && ld > 1e-5 ? dot(sun_h, dir_h) / (ls * ld) : 1.0;
  float azimuth = acos(clamp(cos_azimuth, -1.0, 1.0));
  vec2 uv = sky_view_unit(zenith, azimuth, horizon_zenith);
  return textureLod(sky_view, uv, 0.0).rgb * sunlight;
}

// The sun's disc toward `dir` (scene units), with a soft limb, dimmed and reddened by the
// atmosphere in front of it and hidden by the planet; its radiance dwarfs the sky's.
vec3 sun_disc_radiance(sampler2D transmittance_lut, vec3 dir, float sunlight) {
  float cos_sun = dot(dir, f.sun.direction);
  float disc = smoothstep(f.sun.cos_disc_radius, mix(f.sun.cos_disc_radius, 1.0, 0.3), cos_sun);
  vec3 radiance = vec3(0.0);
  // A loop of 0 or 1 trips, not an if: lavapipe (Mesa 22.3) runs both sides of every branch but
  // leaves a loop once none of its 8 lanes is in it, so only blocks on the disc fetch the LUT.
  for (int once = disc > 0.0 ? 1 : 0; once > 0; --once) {
    vec3 t = sun_transmittance(transmittance_lut, f.atmosphere, camera_radius_km(), dir.y);
    radiance = sunlight * t * disc * 2000.0;
  }
  return radiance;
}

#endif
