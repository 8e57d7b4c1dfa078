#include "renderer/frame_params.h"

#include <cmath>

#include "shared/cloud_math.h"

namespace nimbus {

glm::vec3 compass_direction(float azimuth_deg, float elevation_deg) {
  float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

gpu::WeatherParams make_weather_params(const Scene& scene, uint32_t size) {
  const auto& w = scene.weather;
  return {glm::vec4(w.coverage_bias, w.precipitation_bias, w.type_bias, 0), size,
          static_cast<uint32_t>(w.seed), w.cells, 0};
}

gpu::FrameParams make_frame_params(const Scene& scene, uint32_t width, uint32_t height,
                                   uint64_t frame, uint32_t debug_view) {
  using namespace gpu;
  FrameParams p{};
  const float km = 1000.0f;
  glm::vec3 forward = compass_direction(scene.camera.yaw_deg, scene.camera.pitch_deg);
  glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  glm::vec3 up = glm::cross(right, forward);
  float tan_half = std::tan(glm::radians(scene.camera.fov_deg) * 0.5f);
  p.camera_position = glm::vec4(scene.camera.east_km * km, scene.camera.altitude_m,
                                -scene.camera.north_km * km, scene.camera.altitude_m);
  p.camera_right = glm::vec4(right, tan_half * float(width) / float(height));
  p.camera_up = glm::vec4(up, tan_half);
  p.camera_forward = glm::vec4(forward, 0);

  glm::vec3 sun_dir = compass_direction(scene.sun.azimuth_deg, scene.sun.elevation_deg);
  // The sun's disc is 0.53 degrees across; drawn a little larger so it survives small images.
  p.sun_direction = glm::vec4(sun_dir, std::cos(glm::radians(0.6f)));
  // Sunlight reddens with the air mass it crosses; below the horizon it fades out.
  glm::vec3 sun = scene.sun.intensity * atmosphere_transmittance(sun_dir.y) *
                  glm::smoothstep(-0.05f, 0.02f, sun_dir.y);
  p.sun_radiance = glm::vec4(sun, 0);
  // Ambient light for the clouds from the same sky model: tops see the zenith sky, bases the
  // horizon sky and the ground's bounce.
  glm::vec3 zenith = sky_radiance(glm::vec3(0, 1, 0), sun_dir, sun, 0.76f);
  glm::vec3 horizon(0);
  for (int i = 0; i < 8; ++i)
    horizon += sky_radiance(compass_direction(45.0f * float(i), 5.0f), sun_dir, sun, 0.76f) / 8.0f;
  glm::vec3 ground =
      glm::vec3(scene.sky.ground_albedo) * (sun * std::max(sun_dir.y, 0.0f) / k_pi + zenith);
  p.ambient_top = glm::vec4(zenith * 0.6f + horizon * 0.4f, 0);
  p.ambient_bottom = glm::vec4(horizon * 0.5f + ground * 0.5f, 0);

  p.shell = glm::vec4(scene.clouds.bottom_km * km, scene.clouds.top_km * km,
                      scene.march.max_distance_km * km, scene.march.haze_km * km);
  glm::vec3 wind_dir = compass_direction(scene.wind.direction_deg, 0);
  glm::vec2 downwind(wind_dir.x, wind_dir.z);
  glm::vec2 offset = downwind * scene.wind.speed_mps * scene.time_s;
  p.wind = glm::vec4(offset, scene.wind.skew_m, scene.wind.updraft_mps * scene.time_s);
  p.wind_direction = glm::vec4(downwind, 0, 0);
  p.cloud = glm::vec4(scene.clouds.coverage, scene.clouds.density,
                      scene.clouds.extinction_per_km / km, scene.clouds.erosion);
  p.light = glm::vec4(scene.light.eccentricity, scene.light.silver_intensity,
                      scene.light.silver_spread, scene.light.powder);
  p.light2 = glm::vec4(scene.light.ambient, scene.light.precipitation_absorption,
                       scene.light.cone_length_m, scene.light.multiple_scattering);
  p.noise_scale = glm::vec4(
      1.0f / (scene.noise.base_period_km * km), 1.0f / (scene.noise.detail_period_km * km),
      1.0f / (scene.weather.period_km * km), 1.0f / (scene.noise.curl_period_km * km));
  p.noise2 = glm::vec4(scene.noise.curl_strength_m, scene.cirrus.altitude_km * km,
                       scene.cirrus.coverage, 1.0f / (scene.cirrus.period_km * km));
  // Reference length for adaptive steps: the shell along a horizontal ray.
  glm::vec2 horizontal = shell_interval(scene.camera.altitude_m, 0.0f, p.shell.x, p.shell.y);
  float horizon_length = std::min(horizontal.y - horizontal.x, p.shell.z);
  p.march =
      glm::vec4(scene.march.min_steps, scene.march.max_steps, std::max(horizon_length, 1.0f), 0);
  // Ground/ocean: a bluish grey, scaled by the albedo.
  p.ground = glm::vec4(glm::vec3(scene.sky.ground_albedo) * glm::vec3(0.55f, 0.7f, 0.85f), 0);

  // Temporal: one pixel of each 2x2 block per frame, in an order that spreads them; every pixel
  // is traced once in 4 frames, so its own sample count is frame / 4.   [8.2]
  const bool temporal = scene.temporal.enabled;
  static const uint32_t k_order[4][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  p.trace_scale = temporal ? 2 : 1;
  p.trace_offset_x = temporal ? k_order[frame % 4][0] : 0;
  p.trace_offset_y = temporal ? k_order[frame % 4][1] : 0;
  const uint64_t samples_before = temporal ? frame / 4 : frame;
  // A pixel's new sample joins its running mean with weight 1 / (n + 1), never below the blend.
  p.temporal = glm::vec4(std::max(1.0f / float(samples_before + 1), scene.temporal.blend),
                         scene.temporal.clip_sigma, 0, 0);
  // Ray-start offset within a step, per pixel sample: Halton (base 2) 0.5, 0.25, 0.75, ...
  p.jitter = glm::vec2(halton(static_cast<uint32_t>(samples_before % 1024) + 1, 2), 0);

  // God rays need the sun in front of the camera; its screen position in uv.
  float sun_depth = glm::dot(sun_dir, forward);
  bool sun_in_front = sun_depth > 0.05f;
  glm::vec2 sun_uv(0.5f);
  if (sun_in_front)
    sun_uv = glm::vec2(glm::dot(sun_dir, right) / (sun_depth * p.camera_right.w),
                       -glm::dot(sun_dir, up) / (sun_depth * p.camera_up.w)) *
                 0.5f +
             0.5f;
  p.sun_screen = glm::vec4(sun_uv, 0, 0);
  p.god_rays = glm::vec4(scene.god_rays.strength, scene.god_rays.decay, scene.god_rays.samples,
                         scene.god_rays.enabled && sun_in_front ? 1.0f : 0.0f);
  link_previous(p, nullptr);
  const auto& o = scene.optimise;
  p.flags = (o.early_termination ? NIMBUS_OPT_EARLY_TERMINATION : 0u) |
            (o.adaptive_steps ? NIMBUS_OPT_ADAPTIVE_STEPS : 0u) |
            (o.empty_space_skipping ? NIMBUS_OPT_EMPTY_SPACE_SKIPPING : 0u) |
            (o.cheap_sampling ? NIMBUS_OPT_CHEAP_SAMPLING : 0u) |
            (o.cheap_lighting ? NIMBUS_OPT_CHEAP_LIGHTING : 0u) |
            (scene.march.jitter ? NIMBUS_OPT_JITTER : 0u) | (temporal ? NIMBUS_OPT_TEMPORAL : 0u) |
            (scene.god_rays.enabled ? NIMBUS_OPT_GOD_RAYS : 0u);
  p.debug_view = debug_view;
  p.width = width;
  p.height = height;
  p.frame = static_cast<uint32_t>(frame);
  return p;
}

void link_previous(gpu::FrameParams& p, const gpu::FrameParams* previous) {
  const gpu::FrameParams& from = previous ? *previous : p;
  p.prev_camera_position = from.camera_position;
  p.prev_camera_right = from.camera_right;
  p.prev_camera_up = from.camera_up;
  p.prev_camera_forward = from.camera_forward;
  p.prev_wind = glm::vec4(from.wind.x, from.wind.y, 0, 0);
  p.temporal.z = previous ? 1.0f : 0.0f;
}

}  // namespace nimbus
