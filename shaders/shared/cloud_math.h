// The cloud model's math, shared by the shaders and the CPU tests (see portable.h). Formulas
// follow the team's cloud-model page (a restatement of the thesis, sections in brackets).
#ifndef NIMBUS_CLOUD_MATH_H
#define NIMBUS_CLOUD_MATH_H

#include "portable.h"

#ifdef __cplusplus
namespace nimbus::gpu {
#endif

NIMBUS_CONST float k_pi = 3.14159265358979;
NIMBUS_CONST float k_earth_radius_m = 6371000.0;

NIMBUS_FN float saturate(float x) {
  return clamp(x, 0.0f, 1.0f);
}

// remap(v, lo, hi, nlo, nhi) = nlo + (v - lo) / (hi - lo) * (nhi - nlo)   [5.2]
NIMBUS_FN float remap(float v, float lo, float hi, float nlo, float nhi) {
  return nlo + (v - lo) / (hi - lo) * (nhi - nlo);
}

// Henyey-Greenstein phase function, normalised over the sphere; the thesis prints the exponent as
// 2/3, the correct one is 3/2.   [5.5]  g in (-1, 1): > 0 scatters forward.
NIMBUS_FN float henyey_greenstein(float cos_theta, float g) {
  float g2 = g * g;
  return (1.0f - g2) / (4.0f * k_pi * pow(1.0f + g2 - 2.0f * g * cos_theta, 1.5f));
}

// Silver lining: a second, narrow forward lobe.   [5.5]
// silver_intensity in [0, 1]: strength; silver_spread in [0, 1]: widens the lobe.
NIMBUS_FN float cloud_phase(float cos_theta, float g, float silver_intensity, float silver_spread) {
  return max(henyey_greenstein(cos_theta, g),
             silver_intensity * henyey_greenstein(cos_theta, 0.99f - silver_spread));
}

// Rayleigh phase function, 3/(16 pi) (1 + cos^2).   [5.7]
NIMBUS_FN float rayleigh_phase(float cos_theta) {
  return 3.0f / (16.0f * k_pi) * (1.0f + cos_theta * cos_theta);
}

// Radical inverse in base `base`: the Halton sequence (bases 2 and 3 give 2D jitter).   [8.3]
NIMBUS_FN float halton(uint index, uint base) {
  float result = 0.0f;
  float fraction = 1.0f / float(base);
  while (index > 0u) {
    result += fraction * float(index % base);
    index /= base;
    fraction /= float(base);
  }
  return result;
}

// Distances along a ray to a sphere of radius R + h around the earth's centre, for a ray that
// starts at altitude `altitude` (metres above the ground) with vertical direction component
// `dir_y`. Returns (near, far); near > far means no hit. Written without squaring the earth's
// radius (catastrophic cancellation in float): c = |o|^2 - r^2 = (a - h)(2R + a + h).   [6.3]
NIMBUS_FN vec2 ray_sphere(float altitude, float dir_y, float h) {
  float b = (k_earth_radius_m + altitude) * dir_y;
  float c = (altitude - h) * (2.0f * k_earth_radius_m + altitude + h);
  float disc = b * b - c;
  if (disc < 0.0f) return vec2(1.0f, -1.0f);
  float s = sqrt(disc);
  float q = b >= 0.0f ? -(b + s) : -(b - s);
  float t0 = q;
  float t1 = q != 0.0f ? c / q : 0.0f;
  return vec2(min(t0, t1), max(t0, t1));
}

// The part of a ray inside the cloud shell [bottom, top] (metres above ground), before the ray
// hits the ground. Returns (start, end); start >= end means the ray sees no shell.   [6.3]
NIMBUS_FN vec2 shell_interval(float altitude, float dir_y, float bottom, float top) {
  vec2 inner = ray_sphere(altitude, dir_y, bottom);
  vec2 outer = ray_sphere(altitude, dir_y, top);
  vec2 ground = ray_sphere(altitude, dir_y, 0.0f);
  float t_ground = 1e30f;
  if (ground.x <= ground.y && dir_y < 0.0f) t_ground = ground.x > 0.0f ? ground.x : ground.y;
  float start = 0.0f;
  float end = -1.0f;
  if (altitude < bottom) {
    // Below the shell: enter through the inner sphere, leave through the outer.
    if (inner.x <= inner.y && inner.y > 0.0f) {
      start = inner.y;
      end = outer.y;
    }
  } else if (altitude <= top) {
    start = 0.0f;
    end = (inner.x <= inner.y && inner.x > 0.0f) ? inner.x : outer.y;
  } else if (outer.x <= outer.y && outer.x > 0.0f) {
    start = outer.x;
    end = (inner.x <= inner.y && inner.x > 0.0f) ? inner.x : outer.y;
  }
  end = min(end, t_ground);
  return vec2(start, end);
}

// The part of a ray the march crosses: inside the band [march_bottom, march_top] of the shell
// [bottom, top] (the heights that can hold cloud, renderer/occupied_band.h; the shell itself
// without a profile table), cut at `max_distance` past the point where the ray enters the shell,
// so that a band does not let a ray reach further than the shell would. From inside or above a
// band that starts above the shell's bottom, a ray just below the horizontal can dip under the
// band and rise back into it further on (the ground curves away beneath it): it then marches on
// through the gap to where it leaves the band's top, as the shell's march would have.   [6.3]
NIMBUS_FN vec2 march_interval(float altitude, float dir_y, float bottom, float top,
                              float march_bottom, float march_top, float max_distance) {
  vec2 shell = shell_interval(altitude, dir_y, bottom, top);
  vec2 span = shell_interval(altitude, dir_y, march_bottom, march_top);
  float cap = shell.x + max_distance;
  if (march_bottom > bottom && altitude >= march_bottom) {
    vec2 under = ray_sphere(altitude, dir_y, march_bottom);
    if (under.x <= under.y && under.x > 0.0f && under.y < min(shell.y, cap))
      span.y = min(ray_sphere(altitude, dir_y, march_top).y, shell.y);
  }
  span.y = min(span.y, cap);
  return span;
}

// Density-height gradient of the three cloud types, interpolated by the weather map's type
// (0 stratus, 0.5 stratocumulus, 1 cumulus). h = relative height in the shell, [0, 1].   [5.3]
// Each profile rises from 0 at (x) to 1 at (y) and falls from 1 at (z) to 0 at (w).
NIMBUS_FN float height_gradient(float h, float type) {
  const vec4 stratus = vec4(0.0f, 0.05f, 0.12f, 0.22f);
  const vec4 stratocumulus = vec4(0.0f, 0.10f, 0.30f, 0.50f);
  const vec4 cumulus = vec4(0.0f, 0.08f, 0.55f, 0.95f);
  vec4 p = type < 0.5f ? mix(stratus, stratocumulus, type * 2.0f)
                       : mix(stratocumulus, cumulus, type * 2.0f - 1.0f);
  return saturate(remap(h, p.x, p.y, 0.0f, 1.0f)) * saturate(remap(h, p.z, p.w, 1.0f, 0.0f));
}

// Base shape: Perlin-Worley dilated by the low-frequency Worley fBm, then the height gradient
// `gradient` in [0, 1], then coverage (which also scales: thin where coverage is low).   [5.2, 6.5]
NIMBUS_FN float base_density_graded(vec4 base_noise, float gradient, float coverage) {
  float fbm = 0.625f * base_noise.y + 0.25f * base_noise.z + 0.125f * base_noise.w;
  float base = saturate(remap(base_noise.x, -(1.0f - fbm), 1.0f, 0.0f, 1.0f));
  base *= gradient;
  return saturate(remap(base, 1.0f - coverage, 1.0f, 0.0f, 1.0f)) * coverage;
}

// The same with the classic gradients.
NIMBUS_FN float base_density(vec4 base_noise, float h, float type, float coverage) {
  return base_density_graded(base_noise, height_gradient(h, type), coverage);
}

// ---- the genus profile LUT (renderer/profile_lut.h) -----------------------------------------
// 128 relative heights (x) by 64 weather types (y), RGBA8: R the height gradient, G the erosion
// multiplier. Texel centres sit on the grid's nodes: texel 0 is h = 0 (type 0), the last h = 1.
NIMBUS_CONST float k_profile_lut_heights = 128.0f;
NIMBUS_CONST float k_profile_lut_types = 64.0f;

// Texture coordinates of relative height `h` and weather type `type`, both in [0, 1].
NIMBUS_FN vec2 profile_lut_uv(float h, float type) {
  return vec2((saturate(h) * (k_profile_lut_heights - 1.0f) + 0.5f) / k_profile_lut_heights,
              (saturate(type) * (k_profile_lut_types - 1.0f) + 0.5f) / k_profile_lut_types);
}

// Detail erosion: wispy at the bottom, billowy at the top.   [5.2, 6.5]  erosion in [0, 1].
NIMBUS_FN float eroded_density(float base, vec3 detail_noise, float h, float erosion) {
  float fbm = 0.625f * detail_noise.x + 0.25f * detail_noise.y + 0.125f * detail_noise.z;
  float modifier = mix(fbm, 1.0f - fbm, saturate(h * 10.0f));
  return saturate(remap(base, modifier * erosion, 1.0f, 0.0f, 1.0f));
}

// Light reaching a sample through optical depth `tau` toward the sun: Beer's law with a second,
// softer term for multiple scattering, reduced toward the sun (Schneider 2017), weighted by
// `soft` in [0, 1] (light.soft_beer: 1 the thesis's model, 0 Beer's law alone).   [5.6]
NIMBUS_FN float light_attenuation(float tau, float cos_theta, float soft) {
  float soft_term = exp(-0.25f * tau);
  float t = saturate((cos_theta - 0.7f) / 0.3f);
  return max(exp(-tau), soft * mix(0.7f * soft_term, 0.175f * soft_term, t));
}

// "Powdered sugar": in-scatter probability grows with the optical depth toward the sun, so
// edges that face away from the viewer's sun direction look dark.   [5.6, eq. 20]
// strength in [0, 1] blends from no effect to the full 2 (1 - exp(-2 tau)).
NIMBUS_FN float powder(float tau, float strength) {
  return mix(1.0f, 2.0f * (1.0f - exp(-2.0f * tau)), strength);
}

// Multiply scattered sunlight, an isotropic lobe that fades with depth more slowly than single
// scattering (Wrenninge-style octave: a quarter of the extinction). Not in the thesis; its
// strength is a scene parameter (light.multiple_scattering, default 0 since the octaves: the
// model before them used 2).
NIMBUS_FN float multiple_scattering(float tau) {
  return exp(-0.25f * tau) / (4.0f * k_pi);
}

// Sunlight scattered toward the viewer by a sample at optical depth `tau` toward the sun, as a
// sum of `octaves` multiple-scattering octaves (Wrenninge 2013, as in Frostbite and Unreal).
// Octave 0 is the single-scattering term (Beer's law with `soft` of the soft term, powder, the
// dual-lobe phase); octave i >= 1 stands for light that scattered more often: it sees the optical
// depth times a^i (it got deeper),
// counts b^i and its phase lobes have c^i of the eccentricity (more isotropic), the silver lobe's
// g = 0.99 - spread scaled alike. a, b, c in [0, 1], a <= b (the scene loader checks it), octaves
// in [1, 8]. All octaves reuse the one optical depth the step has: their cost is an exp and a
// phase each. `phase` is octave 0's, cloud_phase(cos_theta, g, silver_intensity, silver_spread),
// which the march computes once a ray.
NIMBUS_FN float octave_scattering(float tau, float cos_theta, float phase, float powder_strength,
                                  float soft, float g, float silver_intensity, float silver_spread,
                                  float octaves, float a, float b, float c) {
  float energy = light_attenuation(tau, cos_theta, soft) * powder(tau, powder_strength) * phase;
  float silver_g = 0.99f - silver_spread;
  float reach = 1.0f, weight = 1.0f, shape = 1.0f;
  for (int i = 1; i < int(octaves); ++i) {
    reach *= a;
    weight *= b;
    shape *= c;
    energy += weight * exp(-reach * tau) *
              cloud_phase(cos_theta, g * shape, silver_intensity, 0.99f - silver_g * shape);
  }
  return energy;
}

// ---- light volume: the light cone baked over the cloud layer around the camera ------------
// A camera-centred box: x and z span +-radius around the camera, each axis warped as
// log(1 + |d| / k_light_volume_warp_m), so texels grow with distance like the pixels that see
// them (about 2 * warp * log(1 + radius / warp) / size at the camera, growing in proportion to
// warp + distance); y is the relative height in the shell. Texel centres sit on the warped
// grid's nodes, edge to edge, so texel 0 is the box's near face and texel size-1 its far one.

NIMBUS_CONST float k_light_volume_warp_m = 2000.0f;

// Warped coordinate in [-1, 1] of a horizontal offset `d` (m) from the camera.
NIMBUS_FN float light_volume_warp(float d, float radius) {
  float w = log(1.0f + abs(d) / k_light_volume_warp_m) / log(1.0f + radius / k_light_volume_warp_m);
  return d < 0.0f ? -w : w;
}

// Its inverse: the offset (m) at warped coordinate `w` in [-1, 1].
NIMBUS_FN float light_volume_unwarp(float w, float radius) {
  float d =
      k_light_volume_warp_m * (exp(abs(w) * log(1.0f + radius / k_light_volume_warp_m)) - 1.0f);
  return w < 0.0f ? -d : d;
}

// Texture coordinate in [0.5 / size, 1 - 0.5 / size] of a grid coordinate `g` in [0, 1].
NIMBUS_FN float light_volume_texcoord(float g, float size) {
  return (saturate(g) * (size - 1.0f) + 0.5f) / size;
}

// Texture coordinates of a point at horizontal offset `offset` (m) from the camera and relative
// shell height `h` in a volume of `size` texels (x, y = height, z).
NIMBUS_FN vec3 light_volume_uvw(vec2 offset, float h, float radius, vec3 size) {
  return vec3(light_volume_texcoord(light_volume_warp(offset.x, radius) * 0.5f + 0.5f, size.x),
              light_volume_texcoord(h, size.y),
              light_volume_texcoord(light_volume_warp(offset.y, radius) * 0.5f + 0.5f, size.z));
}

// The world y of the point at horizontal world position `xz` and height `height` above the
// curved ground (the earth's centre at (0, -R, 0)), without squaring the earth's radius.
NIMBUS_FN float world_y_at_height(vec2 xz, float height) {
  float r = k_earth_radius_m + height;
  float q = dot(xz, xz) / (r * r);
  return height - dot(xz, xz) / (r * (1.0f + sqrt(max(1.0f - q, 0.0f))));
}

// ---- sky: simplified Hoffman-Preetham in-scattering [5.7] ----------------------------------

// Scattering coefficients at sea level, per metre: Rayleigh for 680/550/440 nm, Mie (turbidity
// ~2) grey.
NIMBUS_CONST vec3 k_rayleigh = vec3(5.8e-6f, 13.5e-6f, 33.1e-6f);
NIMBUS_CONST vec3 k_mie = vec3(12e-6f, 12e-6f, 12e-6f);
NIMBUS_CONST float k_rayleigh_height = 8000.0;  // scale heights, metres
NIMBUS_CONST float k_mie_height = 1200.0;

// Relative optical air mass toward elevation `cos_zenith` (Kasten & Young 1989), finite at the
// horizon and below it.
NIMBUS_FN float air_mass(float cos_zenith) {
  float zenith_deg = acos(clamp(cos_zenith, -1.0f, 1.0f)) * 180.0f / k_pi;
  zenith_deg = min(zenith_deg, 93.5f);
  return 1.0f / (max(cos_zenith, 0.0f) + 0.50572f * pow(96.07995f - zenith_deg, -1.6364f));
}

// Transmittance of the atmosphere toward a direction from sea level: the sun's colour reddens
// as its path lengthens.
NIMBUS_FN vec3 atmosphere_transmittance(float cos_zenith) {
  float m = air_mass(cos_zenith);
  return exp(-(k_rayleigh * k_rayleigh_height + k_mie * k_mie_height) * m);
}

// Sky radiance toward `dir` (unit, y up) for a sun of radiance `sun` (already reddened) in
// direction `sun_dir`. mie_g: Mie anisotropy, ~0.76.
NIMBUS_FN vec3 sky_radiance(vec3 dir, vec3 sun_dir, vec3 sun, float mie_g) {
  float cos_theta = dot(dir, sun_dir);
  float m = air_mass(max(dir.y, 0.0f));
  vec3 br = k_rayleigh * k_rayleigh_height;
  vec3 bm = k_mie * k_mie_height;
  vec3 extinction = exp(-(br + bm) * m);
  vec3 phase =
      (br * rayleigh_phase(cos_theta) + bm * henyey_greenstein(cos_theta, mie_g)) / (br + bm);
  // Single-scattered sunlight along the view path (phase per steradian).
  return sun * phase * (vec3(1.0f) - extinction);
}

// The cirrus layer [5.4]: a thin sheet at `layer_altitude`, seen only from below it (a camera
// above it would need the sheet drawn in front of the lower clouds, which the sky pass, drawn
// behind them, cannot). Distance along the ray to the sheet, or -1 where the ray misses it.
NIMBUS_FN float cirrus_distance(float altitude, float dir_y, float layer_altitude) {
  if (altitude >= layer_altitude || dir_y <= 0.0f) return -1.0f;
  return ray_sphere(altitude, dir_y, layer_altitude).y;
}

// Texture coordinates of the cirrus at world point `xz` when the clouds below have drifted by
// `wind_offset_m`: the sheet drifts the same way at twice the speed (jet-level wind above the
// cumulus layer), so the pattern found at `xz` now was at `xz - 2 offset` at time 0. Streaks run
// along the wind: the noise is stretched 4:1 downwind.
NIMBUS_FN vec2 cirrus_uv(vec2 xz, vec2 wind_offset_m, vec2 wind_direction, float frequency) {
  vec2 moved = xz - wind_offset_m * 2.0f;
  vec2 across = vec2(-wind_direction.y, wind_direction.x);
  return vec2(dot(moved, wind_direction) * 0.25f, dot(moved, across)) * frequency;
}

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
