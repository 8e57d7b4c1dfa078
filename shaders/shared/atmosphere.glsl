// The atmosphere on the GPU: lookups of the transmittance and multiple-scattering LUTs and the
// in-scattering integral along a ray, shared by the sky-view, aerial-perspective and irradiance
// passes and the cloud trace. Radiance is per unit of sunlight above the atmosphere (callers
// scale by sun.intensity). km, planet centre at the origin.   [Hillaire 2020, sections 4-5]
#ifndef NIMBUS_ATMOSPHERE_GLSL
#define NIMBUS_ATMOSPHERE_GLSL
#include "shared/atmosphere.h"

// The auto-exposure's gain for this frame (atmosphere.h's auto_exposure_gain), from the sky light
// above the clouds: texel 1 of the 2x1 sky irradiance.
float sky_exposure_gain(sampler2D sky_irradiance) {
  vec3 sky = texelFetch(sky_irradiance, ivec2(1, 0), 0).rgb;
  return auto_exposure_gain(dot(sky, vec3(0.2126, 0.7152, 0.0722)));
}

// Transmittance from radius r toward mu, to space; 0 below the horizon.
vec3 transmittance_lookup(sampler2D lut, AtmosphereParams a, float r, float mu) {
  vec2 size = vec2(textureSize(lut, 0));
  vec2 unit = transmittance_lut_unit(a, r, max(mu, horizon_mu(r, a.shape.x)));
  vec2 uv = vec2(lut_texcoord(unit.x, size.x), lut_texcoord(unit.y, size.y));
  return textureLod(lut, uv, 0.0).rgb;
}

// Sunlight at radius r with the sun at cosine mu_s, per unit of sunlight in space: the
// transmittance, faded as the sun's disc (0.53 degrees) sets behind the planet's horizon.
vec3 sun_transmittance(sampler2D lut, AtmosphereParams a, float r, float mu_s) {
  const float half_disc = 0.0047;  // sin(0.27 degrees)
  float visible = smoothstep(-half_disc, half_disc, mu_s - horizon_mu(r, a.shape.x));
  return visible > 0.0 ? transmittance_lookup(lut, a, r, mu_s) * visible : vec3(0.0);
}

// Multiply scattered light (psi_ms) at radius r for the sun at cosine mu_s.
vec3 multiscatter_lookup(sampler2D lut, AtmosphereParams a, float r, float mu_s) {
  vec2 size = vec2(textureSize(lut, 0));
  vec2 unit = multiscatter_lut_unit(a, r, mu_s);
  return textureLod(lut, vec2(lut_texcoord(unit.x, size.x), lut_texcoord(unit.y, size.y)), 0.0).rgb;
}

// Light in-scattered toward `origin` along `dir` over [0, t_max] km (the ray's exit from the
// atmosphere or its ground hit when t_max < 0), with `steps` samples spread quadratically.
// Single scattering with Rayleigh and Henyey-Greenstein Mie phases plus Hillaire's
// multiple-scattering term; with `ground`, the sunlit ground where the ray hits it. Returns the
// radiance; `transmittance` is the view path's.
vec3 integrate_scattering(sampler2D transmittance_lut, sampler2D multiscatter_lut,
                          AtmosphereParams a, vec3 origin, vec3 dir, vec3 sun_dir, float t_max,
                          int steps, bool ground, out vec3 transmittance) {
  float r = length(origin);
  float mu = dot(origin, dir) / r;
  float t_ground = distance_to_ground(r, mu, a.shape.x);
  bool hits_ground = t_ground >= 0.0;
  float t_end = hits_ground ? t_ground : distance_to_sphere_exit(r, mu, a.shape.y);
  if (t_max >= 0.0 && t_max < t_end) {
    t_end = t_max;
    hits_ground = false;
  }
  float cos_theta = dot(dir, sun_dir);
  float phase_r = rayleigh_phase(cos_theta);
  float phase_m = henyey_greenstein(cos_theta, a.mie.w);
  vec3 radiance = vec3(0.0);
  transmittance = vec3(1.0);
  float n = float(steps);
  for (int i = 0; i < steps; ++i) {
    float t0 = t_end * (float(i) / n) * (float(i) / n);
    float t1 = t_end * (float(i + 1) / n) * (float(i + 1) / n);
    float dt = t1 - t0;
    vec3 p = origin + dir * (0.5 * (t0 + t1));
    float rp = length(p);
    float h = max(rp - a.shape.x, 0.0);
    vec3 density = atmosphere_densities(a, h);
    vec3 scatter_r = vec3(a.rayleigh) * density.x;
    vec3 scatter_m = vec3(a.mie.x * density.y);
    vec3 extinction = atmosphere_extinction(a, h);
    float mu_s = dot(p, sun_dir) / rp;
    vec3 sun = sun_transmittance(transmittance_lut, a, rp, mu_s);
#ifdef NIMBUS_CLOUD_SHADOWED_SCATTERING
    sun *= scattering_cloud_shadow(p);  // the caller's clouds (atmosphere_aerial.comp)
#endif
    vec3 ms = multiscatter_lookup(multiscatter_lut, a, rp, mu_s);
    vec3 source = sun * (scatter_r * phase_r + scatter_m * phase_m) + ms * (scatter_r + scatter_m);
    // Integrated exactly over the step for constant source and extinction (Hillaire, eq. 11
    // onward): energy-conserving however long the step.
    vec3 step_t = exp(-extinction * dt);
    radiance += transmittance * source * (1.0 - step_t) / max(extinction, vec3(1e-7));
    transmittance *= step_t;
  }
  if (ground && hits_ground) {
    vec3 p = origin + dir * t_end;
    float mu_s = dot(normalize(p), sun_dir);
    vec3 sun = transmittance_lookup(transmittance_lut, a, a.shape.x, mu_s) * saturate(mu_s);
    radiance += transmittance * sun * a.shape.z / k_pi;
  }
  return radiance;
}

// Where a world point (m, the cloud model's frame: the camera above the origin) is in the
// atmosphere's frame (km from the planet's centre): the camera stands on the local vertical.
vec3 atmosphere_position(vec3 world, vec3 camera_position, float camera_altitude_m,
                         AtmosphereParams a) {
  vec3 offset = (world - camera_position) * 1e-3;
  return offset + vec3(0.0, a.shape.x + max(camera_altitude_m, 1.0) * 1e-3, 0.0);
}

#endif
