#include "renderer/frame_params.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "renderer/lightning.h"
#include "renderer/phase_integral.h"
#include "shared/atmosphere.h"
#include "shared/cloud_math.h"

namespace nimbus {

glm::vec3 compass_direction(float azimuth_deg, float elevation_deg) {
  float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

gpu::AtmosphereParams make_atmosphere_params(const Scene& scene) {
  using namespace gpu;
  const Scene::Sky& sky = scene.sky;
  // Turbidity is (Rayleigh + Mie optical depth) / Rayleigh optical depth at 550 nm (Preetham
  // 1999), so the aerosols' vertical optical depth is (T - 1) times the air's.
  const float rayleigh_depth_550 = k_rayleigh_scattering_km.y * k_rayleigh_scale_km;
  const float mie_extinction = (sky.turbidity - 1.0f) * rayleigh_depth_550 / k_mie_scale_km;
  AtmosphereParams a{};
  a.rayleigh = vec4(k_rayleigh_scattering_km, k_rayleigh_scale_km);
  a.mie = vec4(mie_extinction * k_mie_albedo, mie_extinction * (1.0f - k_mie_albedo),
               k_mie_scale_km, k_mie_g);
  a.ozone = vec4(k_ozone_absorption_km * sky.ozone, k_ozone_peak_km);
  a.shape = vec4(sky.planet_radius_km, sky.planet_radius_km + k_atmosphere_height_km,
                 sky.ground_albedo, k_ozone_half_width_km);
  return a;
}

glm::vec3 sun_radiance_at_camera(const Scene& scene) {
  using namespace gpu;
  const AtmosphereParams a = make_atmosphere_params(scene);
  const float r = a.shape.x + std::max(scene.camera.altitude_m, 1.0f) * 1e-3f;
  const float mu = std::sin(glm::radians(scene.sun.elevation_deg));
  // The disc (0.53 degrees) sinks below the horizon over its own width.
  const float half_disc = std::sin(glm::radians(0.27f));
  const float horizon = horizon_mu(r, a.shape.x);
  const float visible = glm::smoothstep(-half_disc, half_disc, mu - horizon);
  const glm::vec3 depth = optical_depth_to_top(a, r, std::max(mu, horizon), 256);
  return scene.sun.intensity * glm::exp(-depth) * visible;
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
  p.camera.position =
      glm::vec3(scene.camera.east_km * km, scene.camera.altitude_m, -scene.camera.north_km * km);
  p.camera.altitude_m = scene.camera.altitude_m;
  p.camera.right = right;
  p.camera.tan_half_fov_x = tan_half * float(width) / float(height);
  p.camera.up = up;
  p.camera.tan_half_fov_y = tan_half;
  p.camera.forward = forward;

  glm::vec3 sun_dir = compass_direction(scene.sun.azimuth_deg, scene.sun.elevation_deg);
  p.sun.direction = sun_dir;
  // The sun's disc is 0.53 degrees across; drawn a little larger so it survives small images.
  p.sun.cos_disc_radius = std::cos(glm::radians(0.6f));
  // Sunlight at the camera, through the same atmosphere the LUTs are baked from. The clouds,
  // the sky and the cirrus take theirs from the LUTs at each point; this one colours the god
  // rays.
  p.sun.radiance = sun_radiance_at_camera(scene);
  p.atmosphere = make_atmosphere_params(scene);

  p.clouds.bottom_m = scene.clouds.bottom_km * km;
  p.clouds.top_m = scene.clouds.top_km * km;
  p.clouds.coverage = scene.clouds.coverage;
  p.clouds.density = scene.clouds.density;
  p.clouds.extinction_per_m = scene.clouds.extinction_per_km / km;
  p.clouds.erosion = scene.clouds.erosion;

  glm::vec3 wind_dir = compass_direction(scene.wind.direction_deg, 0);
  glm::vec2 downwind(wind_dir.x, wind_dir.z);
  p.wind.offset_m = downwind * scene.wind.speed_mps * scene.time_s;
  p.wind.direction = downwind;
  p.wind.skew_m = scene.wind.skew_m;
  p.wind.rise_m = scene.wind.updraft_mps * scene.time_s;

  p.noise.base_frequency = 1.0f / (scene.noise.base_period_km * km);
  p.noise.detail_frequency = 1.0f / (scene.noise.detail_period_km * km);
  p.noise.curl_frequency = 1.0f / (scene.noise.curl_period_km * km);
  p.noise.curl_strength_m = scene.noise.curl_strength_m;
  p.weather.frequency = 1.0f / (scene.weather.period_km * km);
  p.cirrus.altitude_m = scene.cirrus.altitude_km * km;
  p.cirrus.coverage = scene.cirrus.coverage;
  p.cirrus.frequency = 1.0f / (scene.cirrus.period_km * km);

  p.light.eccentricity = scene.light.eccentricity;
  p.light.silver_intensity = scene.light.silver_intensity;
  p.light.silver_spread = scene.light.silver_spread;
  p.light.powder = scene.light.powder;
  p.light.ambient = scene.light.ambient;
  p.light.precipitation_absorption = scene.light.precipitation_absorption;
  p.light.cone_length_m = scene.light.cone_length_m;
  p.light.multiple_scattering = scene.light.multiple_scattering;

  p.march.min_steps = scene.march.min_steps;
  p.march.max_steps = scene.march.max_steps;
  p.march.max_distance_m = scene.march.max_distance_km * km;
  set_march_band(p, p.clouds.bottom_m, p.clouds.top_m);

  // Temporal: one pixel of each block x block square per frame (block 2 or 4), in an order that
  // spreads them; every pixel is traced once in block^2 frames, so its own sample count is
  // frame / block^2.   [8.2] The 4x4 order is the Bayer matrix's: the 2x2 order picks the
  // quadrant from the low two bits of the frame and the pixel within it from the next two, so
  // 16 frames visit all 16 pixels and consecutive ones lie far apart.
  const bool temporal = scene.temporal.enabled;
  static const uint32_t k_order[4][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const uint32_t block = temporal ? uint32_t(scene.temporal.block) : 1;
  const uint32_t phase = static_cast<uint32_t>(frame % (block * block));
  p.temporal.trace_scale = block;
  if (block == 4) {
    p.temporal.trace_offset_x = 2 * k_order[phase & 3][0] + k_order[phase >> 2][0];
    p.temporal.trace_offset_y = 2 * k_order[phase & 3][1] + k_order[phase >> 2][1];
  } else {
    p.temporal.trace_offset_x = temporal ? k_order[phase][0] : 0;
    p.temporal.trace_offset_y = temporal ? k_order[phase][1] : 0;
  }
  const uint64_t samples_before = frame / (block * block);
  // A pixel's new sample joins its running mean with weight 1 / (n + 1), never below the blend.
  p.temporal.blend = std::max(1.0f / float(samples_before + 1), scene.temporal.blend);
  p.temporal.clip_sigma = scene.temporal.clip_sigma;
  // Ray-start offset within a step, per pixel sample: Halton (base 2) from index 0, i.e. 0, 0.5,
  // 0.25, 0.75, ..., so that any first 2^k samples of a pixel cover the step evenly (from index 1
  // the first two, 0.5 and 0.25, left half the step unsampled: the 8-frame default frame, two
  // samples per pixel with block 2, was 0.3-3.5 dB further from the converged reference).
  p.march.jitter = halton(static_cast<uint32_t>(samples_before % 1024), 2);

  p.god_rays.strength = scene.god_rays.strength;
  p.god_rays.samples = scene.god_rays.samples;
  p.god_rays.enabled = scene.god_rays.enabled ? 1.0f : 0.0f;
  p.lightning = make_lightning_block(scene);
  link_previous(p, nullptr);
  p.flags = switch_flags(scene);
  p.debug_view = debug_view;
  p.width = width;
  p.height = height;
  p.frame = static_cast<uint32_t>(frame);
  p.sky_model =
      scene.sky.model == "preetham" ? NIMBUS_SKY_MODEL_PREETHAM : NIMBUS_SKY_MODEL_ATMOSPHERE;
  // The march's phase normalised as the reference's (renderer/phase_integral.h).
  p.phase_scale = scene.light.normalised_phase ? cloud_phase_scale(scene) : 1.0f;
  p.profiles = names_profiles(scene) ? 1u : 0u;
  p.keys = make_scene_keys(scene);
  return p;
}

void set_march_band(gpu::FrameParams& p, float bottom_m, float top_m) {
  p.clouds.march_bottom_m = bottom_m;
  p.clouds.march_top_m = top_m;
  // Reference length for adaptive steps: the band along a horizontal ray, wherever that enters
  // it, at most march.max_distance (at least 1 m, so an empty band divides by no zero).
  glm::vec2 horizontal = gpu::shell_interval(p.camera.altitude_m, 0.0f, bottom_m, top_m);
  float horizon_length = std::min(horizontal.y - horizontal.x, p.march.max_distance_m);
  p.march.horizon_length_m = std::max(horizon_length, 1.0f);
}

uint32_t switch_flags(const Scene& scene) {
  uint32_t flags = 0;
  for (const SceneSwitch& s : scene_switches())
    if (s.is_on(scene)) flags |= s.flag;
  return flags;
}

gpu::SceneKeys make_scene_keys(const Scene& scene) {
  gpu::SceneKeys keys{};
#define NIMBUS_GPU_KEY(name, path) keys.name = static_cast<float>(scene.path);
  NIMBUS_GPU_SCENE_KEYS
#undef NIMBUS_GPU_KEY
  return keys;
}

void link_previous(gpu::FrameParams& p, const gpu::FrameParams* previous, bool weather_moves) {
  const gpu::FrameParams& from = previous ? *previous : p;
  p.prev_camera = from.camera;
  p.wind.prev_offset_m = from.wind.offset_m;
  p.temporal.has_history = previous ? 1.0f : 0.0f;
  // A flash starting, flickering or ending makes the history stale where its light reaches.
  p.lightning.changed = 0.0f;
  for (int k = 0; k < NIMBUS_MAX_BOLTS; ++k) {
    p.lightning.prev_intensity[k] = from.lightning.bolts[k].w;
    if (p.lightning.bolts[k].w != from.lightning.bolts[k].w) p.lightning.changed = 1.0f;
  }
  // Still pixels may keep their history unclipped only while the picture changes by motion
  // alone, which the reprojection follows: not while the sun moves (the demo's drag and "play the
  // day" keep the history), the camera travels (content ahead changes with ~0 motion), the
  // weather changes over time (a front moving in) or a flash changes the light; and only once
  // every pixel has been traced (and its history clipped) since the last such change. The first
  // frame is no change: nothing older than it is in the history.
  const bool steady = !weather_moves && p.sun.direction == from.sun.direction &&
                      p.camera.position == from.camera.position && p.lightning.changed == 0.0f;
  if (!previous)
    p.temporal.steady_frames = weather_moves ? 0 : p.temporal.trace_scale * p.temporal.trace_scale;
  else
    p.temporal.steady_frames = steady ? std::min(from.temporal.steady_frames + 1, 1u << 30) : 0;
}

// Generated from NIMBUS_SWITCHES: each row's scene field, flag and benchmark name.
const std::vector<SceneSwitch>& scene_switches() {
#define NIMBUS_SWITCH_ROW(NAME, group, key, bit, bench)                                      \
  {#group "." #key, NIMBUS_OPT_##NAME, bench, [](Scene& s) -> bool& { return s.group.key; }, \
   [](const Scene& s) { return s.group.key; }},
  static const std::vector<SceneSwitch> list = {NIMBUS_SWITCHES(NIMBUS_SWITCH_ROW)};
#undef NIMBUS_SWITCH_ROW
  return list;
}

namespace {
#define NIMBUS_VIEW_VALUE(NAME, name, value) value,
constexpr uint32_t k_view_values[] = {NIMBUS_DEBUG_VIEWS(NIMBUS_VIEW_VALUE)};
#undef NIMBUS_VIEW_VALUE
constexpr bool values_are_positions() {
  for (uint32_t i = 0; i < std::size(k_view_values); ++i)
    if (k_view_values[i] != i) return false;
  return true;
}
// The CLI and the demo turn a name's position into the view's value.
static_assert(values_are_positions(), "NIMBUS_DEBUG_VIEWS values must be 0, 1, 2, ... in order");

std::vector<std::string> view_names(char space) {
  std::vector<std::string> out;
#define NIMBUS_VIEW_NAME(NAME, name, value) out.push_back(#name);
  NIMBUS_DEBUG_VIEWS(NIMBUS_VIEW_NAME)
#undef NIMBUS_VIEW_NAME
  for (std::string& n : out) std::replace(n.begin(), n.end(), '_', space);
  return out;
}
}  // namespace

const std::vector<std::string>& debug_view_names() {
  static const std::vector<std::string> names = view_names('-');
  return names;
}

const std::vector<std::string>& debug_view_labels() {
  static const std::vector<std::string> labels = view_names(' ');
  return labels;
}

}  // namespace nimbus
