#version 460
// Path-traced reference of the real-time clouds: an unbiased Monte-Carlo estimate of the light
// through exactly the density field the march reads (shared/cloud_density.glsl: the same baked
// noise, weather map, wind, time and keys), lit by the same sun and sky. Per sample and pixel:
// delta tracking through the cloud shell with the majorant sigma * clouds.density (the field
// never exceeds it), next-event estimation toward the sun with ratio-tracked transmittance and
// the sun's light from the atmosphere's transmittance LUT, a new direction drawn from the
// model's own dual-lobe phase, the sky-view LUT as the light of paths that leave the shell, and
// Russian roulette after the third bounce. A path that leaves before any collision sees the
// real-time sky image (sun disc and cirrus included); one that collides is seen through the
// aerial perspective at its first collision. Adds `samples` samples a pixel to the previous sum
// (rgb radiance, a the fraction of paths that hit cloud); the host divides by the count.
#include "shared/reference_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler3D base_noise;
layout(set = 0, binding = 2) uniform sampler3D detail_noise;
layout(set = 0, binding = 3) uniform sampler2D noise_2d;
layout(set = 0, binding = 4) uniform sampler2D weather_map;
layout(set = 0, binding = 5) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 6) uniform sampler2D sky_view;
layout(set = 0, binding = 7) uniform sampler2D sky_irradiance;  // 2 x 1: the exposure's gain
layout(set = 0, binding = 8) uniform sampler3D aerial_perspective;
layout(set = 0, binding = 9) uniform sampler2D sky;       // the real-time frame's sky image
layout(set = 0, binding = 10) uniform sampler2D previous;  // the sum so far (history)
layout(set = 0, binding = 11, rgba32f) uniform writeonly image2D sum_out;
layout(set = 0, binding = 12) uniform sampler2D cloud_profiles;  // renderer/profile_lut.h
layout(push_constant) uniform Push { ReferenceParams p; };

#include "shared/sky.glsl"

#include "shared/cloud_density.glsl"

// ---- random numbers: PCG (32-bit LCG state, permuted output) ------------------------------
// Each path's stream starts where a hash of its pixel and sample puts it in the LCG's 2^32
// period. (Iterating the hash itself instead gave samples whose mean depended on the sample
// index range, visible as a floor under the error in the convergence test.)
uint rng;
uint pcg_hash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}
// Uniform in [0, 1), 24 bits.
float rand() {
  rng = rng * 747796405u + 2891336453u;
  uint word = ((rng >> ((rng >> 28u) + 4u)) ^ rng) * 277803737u;
  return float(((word >> 22u) ^ word) >> 8u) * (1.0 / 16777216.0);
}

// A path never takes more tentative steps than this along one segment (a 400 km horizon ray
// at the majorant of 40/km takes 16 000; the guard only stops a runaway loop).
const int k_max_tracking_steps = 200000;

bool furnace() { return p.environment.w > 0.0; }

// The shell along a ray from any point (the geometry is the same about every vertical), capped
// at march.max_distance_km as the real-time march is.
vec2 shell_span(vec3 origin, vec3 dir) {
  vec3 up = normalize(origin + vec3(0.0, k_earth_radius_m, 0.0));
  vec2 span = shell_interval(height_of(origin), dot(dir, up), f.clouds.bottom_m, f.clouds.top_m);
  span.y = min(span.y, span.x + f.march.max_distance_m);
  return span;
}

// Delta tracking: distance to the first real collision in [span.x, span.y], or -1 when the
// ray leaves. A tentative collision at density d is real with probability d / clouds.density.
float free_flight(vec3 origin, vec3 dir, vec2 span) {
  float majorant = f.clouds.extinction_per_m * f.clouds.density;
  if (span.y <= span.x || majorant <= 0.0) return -1.0;
  float t = span.x;
  for (int i = 0; i < k_max_tracking_steps; ++i) {
    t -= log(1.0 - rand()) / majorant;
    if (t >= span.y) return -1.0;
    float density = density_at(locate(origin + dir * t), 0.0);
    if (rand() * f.clouds.density < density) return t;
  }
  return -1.0;
}

// Ratio tracking: transmittance along the ray through its shell span, with Russian roulette
// once it falls below 0.1 (unbiased: survivors double).
float transmittance_to(vec3 origin, vec3 dir) {
  vec2 span = shell_span(origin, dir);
  float majorant = f.clouds.extinction_per_m * f.clouds.density;
  if (span.y <= span.x || majorant <= 0.0) return 1.0;
  float t = span.x, transmittance = 1.0;
  for (int i = 0; i < k_max_tracking_steps; ++i) {
    t -= log(1.0 - rand()) / majorant;
    if (t >= span.y) break;
    transmittance *= 1.0 - density_at(locate(origin + dir * t), 0.0) / f.clouds.density;
    if (transmittance < 0.1) {
      if (rand() < 0.5) return 0.0;
      transmittance *= 2.0;
    }
  }
  return transmittance;
}

// ---- the phase function: the real-time model's, cloud_math.h's cloud_phase ------------------
// cos of a direction drawn from Henyey-Greenstein g around the current direction.
float sample_hg_cos(float g, float u) {
  if (abs(g) < 1e-3) return 1.0 - 2.0 * u;
  float s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
  return clamp((1.0 + g * g - s * s) / (2.0 * g), -1.0, 1.0);
}

// The reference's phase: the model's dual-lobe one (the larger of the main and silver lobes),
// scaled to integrate to 1 over the sphere (p.phase_scale), so that scattering conserves energy:
// the model's own integrates to more than 1 with the silver lobe on, which a path scattering many
// times would multiply up without bound.
float phase_of(float cos_theta) {
  return cloud_phase(cos_theta, f.light.eccentricity, f.light.silver_intensity,
                     f.light.silver_spread) * p.phase_scale;
}

// A new direction around `dir` from the mixture of the two lobes (main lobe weight 1, silver
// lobe silver_intensity); `weight` is phase / pdf, at most (1 + silver_intensity) * phase_scale.
vec3 sample_phase(vec3 dir, out float weight) {
  float g1 = f.light.eccentricity, g2 = 0.99 - f.light.silver_spread;
  float s = f.light.silver_intensity;
  float cos_theta = sample_hg_cos(rand() * (1.0 + s) < 1.0 ? g1 : g2, rand());
  float pdf = (henyey_greenstein(cos_theta, g1) + s * henyey_greenstein(cos_theta, g2)) / (1.0 + s);
  weight = phase_of(cos_theta) / pdf;
  float sin_theta = sqrt(max(0.0, 1.0 - cos_theta * cos_theta));
  float phi = 2.0 * k_pi * rand();
  vec3 a = abs(dir.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 t = normalize(cross(a, dir)), b = cross(dir, t);
  return normalize(dir * cos_theta + (t * cos(phi) + b * sin(phi)) * sin_theta);
}

// ---- lights --------------------------------------------------------------------------------
// Sunlight at a point (scene units), as the real-time trace's sun_at: through the air above it.
vec3 sun_light_at(vec3 world, float sunlight) {
  vec3 q = atmosphere_position(world, f.camera.position, f.camera.altitude_m, f.atmosphere);
  float r = length(q);
  return sunlight * sun_transmittance(transmittance_lut, f.atmosphere, r, dot(q, f.sun.direction) / r);
}

// Light from where a path leaves the shell: the sky (and the sunlit ground below the horizon)
// from the sky-view LUT; the sun's disc is not in it, next-event estimation carries the sun.
vec3 environment_light(vec3 dir, float sunlight) {
  if (furnace()) return p.environment.rgb;
  return p.sky_light != 0u ? sky_view_radiance(sky_view, dir, sunlight) : vec3(0.0);
}

// One path through `pixel`; `hit` says whether it collided with cloud.
vec3 trace_path(ivec2 pixel, float sunlight, out float hit) {
  // Through the pixel's centre, as the real-time march (which jitters along the ray, not across).
  vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(f.width, f.height));
  vec3 origin = f.camera.position;
  // The camera ray's shell span as the real-time march computes it.
  vec2 span = shell_interval(f.camera.altitude_m, dir.y, f.clouds.bottom_m, f.clouds.top_m);
  span.y = min(span.y, span.x + f.march.max_distance_m);
  float t = free_flight(origin, dir, span);
  hit = t >= 0.0 ? 1.0 : 0.0;
  if (t < 0.0) return furnace() ? p.environment.rgb : texelFetch(sky, pixel, 0).rgb;
  float first_distance = t;

  vec3 radiance = vec3(0.0), throughput = vec3(1.0);
  for (uint bounce = 1u;; ++bounce) {
    vec3 x = origin + dir * t;
    Point s = locate(x);
    // Rain clouds absorb: the model's factor 1 + precipitation * absorption divides the light
    // the march in-scatters, so here it is the single-scattering albedo's inverse.
    float absorb = 1.0 + s.weather.g * f.light.precipitation_absorption;
    if (!furnace()) {
      throughput /= absorb;
      radiance += throughput * phase_of(dot(dir, f.sun.direction)) * sun_light_at(x, sunlight) *
                  transmittance_to(x, f.sun.direction);
    }
    float weight;
    dir = sample_phase(dir, weight);
    throughput *= weight;
    if (bounce >= 3u) {
      float survive = min(0.95, max(throughput.r, max(throughput.g, throughput.b)));
      if (rand() >= survive) break;
      throughput /= survive;
    }
    origin = x;
    t = free_flight(origin, dir, shell_span(origin, dir));
    if (t < 0.0) {
      radiance += throughput * environment_light(dir, sunlight);
      break;
    }
    if (bounce >= p.max_bounces) break;  // a further scattering event: beyond the limit
  }
  if (furnace()) return radiance;
  // Seen through the air in front of the first collision: the real-time trace's through_air
  // for one opaque sample at that distance.
  vec2 uv = (vec2(pixel) + 0.5) / vec2(f.width, f.height);
  float w = aerial_slice_unit(first_distance, f.march.max_distance_m);
  float size = float(textureSize(aerial_perspective, 0).z);
  vec4 air = textureLod(aerial_perspective, vec3(uv, w), 0.0);
  float near = saturate(w * size * 2.0);
  return radiance * mix(1.0, air.a, near) + air.rgb * sunlight * near;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(p.width) || pixel.y >= int(p.height)) return;
  float sunlight = exposed_sunlight(sky_irradiance);
  vec4 sum = p.first != 0u ? vec4(0.0) : texelFetch(previous, pixel, 0);
  uint pixel_seed = pcg_hash(uint(pixel.x) + pcg_hash(uint(pixel.y)));
  for (uint i = 0u; i < p.samples; ++i) {
    rng = pcg_hash(pixel_seed ^ pcg_hash(p.first_sample + i));
    float hit;
    vec3 radiance = trace_path(pixel, sunlight, hit);
    // A NaN or infinity from one path would poison the whole sum; count it as black.
    if (any(isnan(radiance)) || any(isinf(radiance))) radiance = vec3(0.0);
    sum += vec4(radiance, hit);
  }
  imageStore(sum_out, pixel, sum);
}
