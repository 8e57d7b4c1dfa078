#version 460
// Cloud trace: march each camera ray through the cloud shell, front to back, with the Nubis
// density and lighting model. Output: rgb = in-scattered light (premultiplied), a = 1 -
// transmittance, and the transmittance-weighted distance of the cloud (for reprojection).
// With f.temporal.trace_scale = 2 it traces one pixel of every 2x2 block into a quarter-size
// image, the pixel given by f.temporal.trace_offset_x/y (rotating over 4 frames)   [8.2]. Each
// optimisation of the thesis is a switch in f.flags; with all of them off the picture is the same, only slower.
// [6.3-6.7, 7.1-7.4]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform Frame { FrameParams f; };
layout(set = 0, binding = 1) uniform sampler3D base_noise;
layout(set = 0, binding = 2) uniform sampler3D detail_noise;
layout(set = 0, binding = 3) uniform sampler2D noise_2d;
layout(set = 0, binding = 4) uniform sampler2D weather_map;
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D cloud_out;
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2D debug_out;
layout(set = 0, binding = 7) buffer Counters { CloudCounters counters; };
layout(set = 0, binding = 8, r32f) uniform writeonly image2D depth_out;

#include "shared/sky.glsl"

bool enabled(uint flag) { return (f.flags & flag) != 0u; }

// Work done by this invocation, added to the counters once at the end.
uint n_steps = 0u, n_density = 0u, n_cheap = 0u, n_light = 0u;

struct Point {
  vec3 p;           // noise-space position (m): x, height above ground, z, moved by the wind
  float h;          // relative height in the shell, [0, 1]
  vec3 weather;     // coverage, precipitation, type
};

Point locate(vec3 world) {
  Point s;
  float height = length(world + vec3(0.0, k_earth_radius_m, 0.0)) - k_earth_radius_m;
  s.h = saturate((height - f.clouds.bottom_m) / (f.clouds.top_m - f.clouds.bottom_m));
  // Wind moves the clouds; their tops lean further downwind (skew); a slow updraft.   [6.5]
  vec2 xz = world.xz - f.wind.offset_m - f.wind.direction * f.wind.skew_m * s.h;
  s.p = vec3(xz.x, height - f.wind.rise_m, xz.y);
  s.weather = textureLod(weather_map, xz * f.weather.frequency, 0.0).rgb;
  return s;
}

float base_at(Point s, float lod) {
  vec4 noise = textureLod(base_noise, s.p * f.noise.base_frequency, lod);
  float coverage = saturate(s.weather.r * f.clouds.coverage);
  return base_density(noise, s.h, s.weather.b, coverage);
}

// Full density: base shape eroded by curl-distorted detail noise. With cheap sampling, the
// detail fetch is skipped where the base is empty (it cannot add density there).   [7.3]
float density_at(Point s, float lod) {
  float base = base_at(s, lod);
  if (base <= 0.0 && enabled(NIMBUS_OPT_CHEAP_SAMPLING)) {
    ++n_cheap;
    return 0.0;
  }
  ++n_density;
  vec2 curl = textureLod(noise_2d, s.p.xz * f.noise.curl_frequency, 0.0).rg * 2.0 - 1.0;
  vec3 q = s.p + vec3(curl.x, 0.0, curl.y) * f.noise.curl_strength_m * (1.0 - s.h);
  vec3 detail = textureLod(detail_noise, q * f.noise.detail_frequency, lod).rgb;
  return eroded_density(base, detail, s.h, f.clouds.erosion) * f.clouds.density;
}

// Cheap base-only sample for empty-space skipping.
float cheap_density_at(Point s) {
  ++n_cheap;
  return base_at(s, 0.0);
}

// Fixed kernel of offsets for the light cone (unit-ish vectors, index-scaled).   [6.6]
const vec3 k_cone[6] = vec3[6](vec3(0.38, -0.62, 0.15), vec3(-0.70, 0.22, 0.45),
                               vec3(0.10, 0.55, -0.80), vec3(0.55, 0.35, 0.60),
                               vec3(-0.25, -0.75, -0.40), vec3(-0.60, 0.10, -0.55));

// Density toward the sun, summed along a cone of 6 samples at growing distance and spread, each
// from a coarser mip, plus one long-distance sample; returns sum(density * step) in metres.
float light_density(vec3 world) {
  vec3 sun = f.sun.direction;
  float step_len = f.light.cone_length_m / 6.0;
  float sum = 0.0;
  for (int i = 0; i < 6; ++i) {
    vec3 q = world + sun * (float(i) + 0.5) * step_len + k_cone[i] * step_len * float(i) * 0.5;
    sum += density_at(locate(q), float(i) * 0.5) * step_len;
    ++n_light;
  }
  vec3 far_point = world + sun * f.light.cone_length_m * 3.0;
  sum += density_at(locate(far_point), 3.0) * f.light.cone_length_m * 2.0;
  ++n_light;
  return sum;
}

void main() {
  uvec2 cell = gl_GlobalInvocationID.xy;
  uvec2 trace_size =
      (uvec2(f.width, f.height) + f.temporal.trace_scale - 1u) / f.temporal.trace_scale;
  if (cell.x >= trace_size.x || cell.y >= trace_size.y) return;
  uvec2 pixel = min(cell * f.temporal.trace_scale +
                        uvec2(f.temporal.trace_offset_x, f.temporal.trace_offset_y),
                    uvec2(f.width, f.height) - 1u);
  vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(f.width, f.height));
  vec3 origin = f.camera.position;
  vec2 span = shell_interval(f.camera.altitude_m, dir.y, f.clouds.bottom_m, f.clouds.top_m);
  span.y = min(span.y, span.x + f.march.max_distance_m);

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  float depth_weight = 0.0, depth_sum = 0.0, debug_density = 0.0, debug_light = 0.0;
  if (span.y > span.x) {
    float length_m = span.y - span.x;
    // Adaptive steps: horizon rays are longest and get the most steps.   [7.2]
    float steps = enabled(NIMBUS_OPT_ADAPTIVE_STEPS)
                      ? mix(f.march.min_steps, f.march.max_steps,
                            saturate(length_m / f.march.horizon_length_m))
                      : f.march.max_steps;
    float dt = length_m / steps;
    // Start inside the first step: per-pixel dither plus the frame's Halton jitter.   [8.3]
    float dither = fract(52.9829189 * fract(dot(vec2(pixel), vec2(0.06711056, 0.00583715))));
    float offset = fract(dither + (enabled(NIMBUS_OPT_JITTER) ? f.march.jitter : 0.0));
    float t = span.x + offset * dt;

    float cos_theta = dot(dir, f.sun.direction);
    float phase = cloud_phase(cos_theta, f.light.eccentricity, f.light.silver_intensity,
                              f.light.silver_spread);
    float sigma = f.clouds.extinction_per_m;
    bool in_cloud = !enabled(NIMBUS_OPT_EMPTY_SPACE_SKIPPING);
    int empty_run = 0;
    int guard = int(steps) * 2 + 8;

    while (t < span.y && guard-- > 0) {
      ++n_steps;
      vec3 world = origin + dir * t;
      Point s = locate(world);
      if (!in_cloud) {
        // Empty-space skipping: cheap samples at double the step until one finds cloud, then
        // step back one step and sample fully from there.   [7.4]
        if (cheap_density_at(s) <= 0.0) {
          t += 2.0 * dt;
          continue;
        }
        in_cloud = true;
        empty_run = 0;
        t = max(t - dt, span.x);
        continue;
      }
      float density = density_at(s, 0.0);
      bool light_here = density > 0.0 || !enabled(NIMBUS_OPT_CHEAP_LIGHTING);
      float tau_light = 0.0;
      if (light_here)
        tau_light =
            light_density(world) * sigma * (1.0 + s.weather.g * f.light.precipitation_absorption);
      if (density > 0.0) {
        empty_run = 0;
        float sigma_t = sigma * density;
        // Precipitation absorbs more: rain clouds are darker.   [5.6]
        float absorb = 1.0 + s.weather.g * f.light.precipitation_absorption;
        float energy =
            light_attenuation(tau_light, cos_theta) * powder(tau_light, f.light.powder) * phase;
        // Light scattered many times inside the cloud comes out nearly isotropically; without it a
        // cloud lit from behind the viewer would only see HG's weak back lobe.
        energy += f.light.multiple_scattering * multiple_scattering(tau_light);
        // Bases get less in-scattered light than tops (Schneider 2017's height term).
        float vertical = pow(saturate(remap(s.h, 0.07, 0.24, 0.25, 1.0)), 0.8);
        vec3 ambient = mix(f.sky.ambient_bottom, f.sky.ambient_top, s.h) * f.light.ambient;
        vec3 radiance = (f.sun.radiance * energy * vertical + ambient) / absorb;
        float step_transmittance = exp(-sigma_t * dt);
        color += transmittance * radiance * (1.0 - step_transmittance);
        depth_sum += transmittance * (1.0 - step_transmittance) * t;
        depth_weight += transmittance * (1.0 - step_transmittance);
        transmittance *= step_transmittance;
        debug_density += density * dt;
        debug_light = max(debug_light, tau_light);
        if (transmittance < 0.01 && enabled(NIMBUS_OPT_EARLY_TERMINATION)) break;
      } else if (enabled(NIMBUS_OPT_EMPTY_SPACE_SKIPPING) && ++empty_run >= 4) {
        in_cloud = false;
      }
      t += dt;
    }
    atomicAdd(counters.rays, 1u);
  }

  // Aerial perspective: distant clouds fade into the sky behind them.
  float alpha = 1.0 - transmittance;
  float distance_m = 0.0;
  if (depth_weight > 0.0) {
    distance_m = depth_sum / depth_weight;
    float haze = 1.0 - exp(-distance_m / f.march.haze_m);
    color = mix(color, sky_without_sun(dir) * alpha, haze);
  }
  imageStore(cloud_out, ivec2(cell), vec4(color, alpha));
  imageStore(depth_out, ivec2(cell), vec4(distance_m));
  imageStore(debug_out, ivec2(cell),
             vec4(debug_density * 1e-3, transmittance, float(n_steps), debug_light));
  atomicAdd(counters.steps, n_steps);
  atomicAdd(counters.density_samples, n_density);
  atomicAdd(counters.cheap_samples, n_cheap);
  atomicAdd(counters.light_samples, n_light);
}
