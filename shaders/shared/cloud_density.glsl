// The cloud density field and the light cone toward the sun, shared by the cloud trace
// (clouds.comp) and the light volume that bakes the cone (light_volume.comp). Needs `f`
// (FrameParams) and the samplers base_noise, detail_noise, noise_2d, weather_map and
// cloud_profiles (the genus profile LUT) in scope.
// Counts its work in n_density, n_cheap and n_light.   [5.2-5.6, 6.5-6.6, 7.3]
#ifndef NIMBUS_CLOUD_DENSITY_GLSL
#define NIMBUS_CLOUD_DENSITY_GLSL
#include "shared/cloud_math.h"

// The optimisation switches and whether the scene names a profile table. The cloud trace defines
// both as specialisation constants of the graph's scene (cloud_trace.glsl), so the code a
// switch rules out is not in its pipeline; the other shaders read them from the frame.
#ifndef NIMBUS_FLAGS
#define NIMBUS_FLAGS f.flags
#endif
#ifndef NIMBUS_PROFILES
#define NIMBUS_PROFILES (f.profiles != 0u)
#endif
bool enabled(uint flag) { return (NIMBUS_FLAGS & flag) != 0u; }

// The noise and weather fetches the work counters count (timing/fetch_counts.h; the trace's
// light-volume read does the same in cloud_trace.glsl). With NIMBUS_FETCH_TWICE (a
// specialisation constant of the trace and the light volume, set only by `nimbus bench`) each
// is taken a second time, 0.37 texture units away: the pass's extra time is then what its
// fetches cost in place, with its own coherence and divergence, which the probes cannot see.
// The second result can only win where a channel of a filtered unorm texel (0 to 1) exceeds 2,
// which never happens, so the picture and the counters are those of one fetch. A compiler could
// in principle know the range of a unorm texel and drop the fetch; lavapipe's does not (the
// bench's first form added 1e-9 times the second result, which no compiler may drop, and cost
// the same: docs/benchmarks.md, ninth round). All four channels are tested, so that a driver
// cannot narrow the second fetch to the channels its caller reads. The lightning's
// lookups (bolt_gates, flash_light in cloud_trace.glsl) go through here too, uncounted, so the
// bench does not price scenes with lightning.
#ifndef NIMBUS_FETCH_TWICE
#define NIMBUS_FETCH_TWICE false
#endif
#define NIMBUS_CLOUD_FETCH(Sampler, Coord)                 \
  vec4 cloud_fetch(Sampler map, Coord at, float lod) {      \
    vec4 value = textureLod(map, at, lod);                  \
    if (NIMBUS_FETCH_TWICE) {                               \
      vec4 again = textureLod(map, at + 0.37, lod);         \
      if (any(greaterThan(again, vec4(2.0)))) value = again; \
    }                                                       \
    return value;                                           \
  }
NIMBUS_CLOUD_FETCH(sampler2D, vec2)  // the weather map, the curl
NIMBUS_CLOUD_FETCH(sampler3D, vec3)  // the base and detail noise

// Work done by this invocation, added to the counters once at the end.
uint n_steps = 0u, n_density = 0u, n_cheap = 0u, n_light = 0u;

struct Point {
  vec3 p;        // noise-space position (m): x, height above ground, z, moved by the wind
  float h;       // relative height in the shell, [0, 1]
  vec3 weather;  // coverage, precipitation, type
  vec2 profile;  // the genus profile here: height gradient, erosion multiplier (f.profiles only)
};

// Height above the (curved) ground of a world point.
float height_of(vec3 world) {
  return length(world + vec3(0.0, k_earth_radius_m, 0.0)) - k_earth_radius_m;
}

Point locate(vec3 world) {
  Point s;
  float height = height_of(world);
  s.h = saturate((height - f.clouds.bottom_m) / (f.clouds.top_m - f.clouds.bottom_m));
  // Wind moves the clouds; their tops lean further downwind (skew); a slow updraft.   [6.5]
  vec2 xz = world.xz - f.wind.offset_m - f.wind.direction * f.wind.skew_m * s.h;
  s.p = vec3(xz.x, height - f.wind.rise_m, xz.y);
  s.weather = cloud_fetch(weather_map, xz * f.weather.frequency, 0.0).rgb;
  // clouds.genus_type >= 0: one genus (profile row) for the whole sky.
  if (f.keys.clouds_genus_type >= 0.0) s.weather.b = f.keys.clouds_genus_type;
  s.profile = vec2(0.0, 1.0);
  if (NIMBUS_PROFILES) s.profile = textureLod(cloud_profiles, profile_lut_uv(s.h, s.weather.b), 0.0).rg;
  return s;
}

// The base shape, its height gradient from the profile LUT when the scene names a table, else
// the classic analytic gradients (the default look, kept exactly).
float base_at(Point s, float lod) {
  vec4 noise = cloud_fetch(base_noise, s.p * f.noise.base_frequency, lod);
  float coverage = saturate(s.weather.r * f.clouds.coverage);
  if (NIMBUS_PROFILES) return base_density_graded(noise, s.profile.x, coverage);
  return base_density(noise, s.h, s.weather.b, coverage);
}

// Full density: base shape eroded by curl-distorted detail noise. With cheap sampling, the
// detail fetch is skipped where the base is empty (it cannot add density there).   [7.3]
float density_from_base(Point s, float base, float lod) {
  if (base <= 0.0 && enabled(NIMBUS_OPT_CHEAP_SAMPLING)) {
    ++n_cheap;
    return 0.0;
  }
  ++n_density;
  vec2 curl = cloud_fetch(noise_2d, s.p.xz * f.noise.curl_frequency, 0.0).rg * 2.0 - 1.0;
  vec3 q = s.p + vec3(curl.x, 0.0, curl.y) * f.noise.curl_strength_m * (1.0 - s.h);
  vec3 detail = cloud_fetch(detail_noise, q * f.noise.detail_frequency, lod).rgb;
  float erosion = NIMBUS_PROFILES ? f.clouds.erosion * s.profile.y : f.clouds.erosion;
  return eroded_density(base, detail, s.h, erosion) * f.clouds.density;
}

float density_at(Point s, float lod) { return density_from_base(s, base_at(s, lod), lod); }

// Fixed kernel of offsets for the light cone (unit-ish vectors, index-scaled).   [6.6]
const vec3 k_cone[6] = vec3[6](vec3(0.38, -0.62, 0.15), vec3(-0.70, 0.22, 0.45),
                               vec3(0.10, 0.55, -0.80), vec3(0.55, 0.35, 0.60),
                               vec3(-0.25, -0.75, -0.40), vec3(-0.60, 0.10, -0.55));

// k_cone[i], by selects rather than an index: the march's cone index varies per lane, and
// lavapipe reads a constant array at a varying index through memory, which cost 12-20% of the
// trace at 640x360 (186-200 ms with the index, 161-163 without, two runs).
vec3 cone_offset(int i) {
  vec3 v = k_cone[5];
  v = i == 4 ? k_cone[4] : v;
  v = i == 3 ? k_cone[3] : v;
  v = i == 2 ? k_cone[2] : v;
  v = i == 1 ? k_cone[1] : v;
  return i == 0 ? k_cone[0] : v;
}

// Cone sample i (0-5 along the cone, 6 the long-distance one) of the point `world`: where it
// lies, the mip it reads (coarser further out) and the length of ray it stands for (m).
vec3 cone_point(vec3 world, int i) {
  float step_len = f.light.cone_length_m / 6.0;
  if (i == 6) return world + f.sun.direction * f.light.cone_length_m * 3.0;
  return world + f.sun.direction * (float(i) + 0.5) * step_len +
         cone_offset(i) * step_len * float(i) * 0.5;
}
// Whole mips, i/2 rounded down: a fractional one blends two mip levels, and lavapipe (Mesa 22.3)
// then fetches both for every lane of the pass; the trace at 1280x720 took 247 ms with i/2 and
// 226-230 with whole mips (PSNR 0.0-0.4 dB lower against the converged reference, 320x180).
float cone_lod(int i) { return i == 6 ? 3.0 : float(i / 2); }
float cone_length(int i) {
  return i == 6 ? f.light.cone_length_m * 2.0 : f.light.cone_length_m / 6.0;
}

// One sample of the light cone: density * length (m) of cone sample i.
float cone_sample(vec3 world, int i) {
  ++n_light;
  return density_at(locate(cone_point(world, i)), cone_lod(i)) * cone_length(i);
}

// Density toward the sun, summed along a cone of 6 samples at growing distance and spread, each
// from a coarser mip, plus one long-distance sample; returns sum(density * step) in metres.
// Samples first..6 of it (the whole cone from 0).
float light_density_from(vec3 world, int first) {
  float sum = 0.0;
  for (int i = first; i < 7; ++i) sum += cone_sample(world, i);
  return sum;
}
float light_density(vec3 world) { return light_density_from(world, 0); }

// With the light volume the trace samples the cone's first k_cone_near samples itself (the light
// changes fastest there, within ~200 m of a sunlit face) and reads the rest from the volume.
const int k_cone_near = 2;

#endif
