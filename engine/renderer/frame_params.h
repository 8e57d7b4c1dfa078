// Scene (user units) -> FrameParams (what the shaders read), on the CPU.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/scene.h"
#include "shared/gpu_params.h"

namespace nimbus {

// `scene` as it stands at `frame` (scene_at_frame). The previous-frame fields describe this
// frame's own camera until link_previous() fills them in.
gpu::FrameParams make_frame_params(const Scene& scene, uint32_t width, uint32_t height,
                                   uint64_t frame, uint32_t debug_view);

// The heights the march crosses, metres above the ground (FrameParams.clouds.march_bottom_m and
// march_top_m: make_frame_params sets the shell, renderer/occupied_band.h may narrow it), and the
// adaptive steps' reference length, the band along a horizontal ray from the camera.
void set_march_band(gpu::FrameParams& p, float bottom_m, float top_m);

// Every Number, Integer and Switch key of `scene` as FrameParams.keys holds it.
gpu::SceneKeys make_scene_keys(const Scene& scene);

// Copies the camera, wind and lightning intensities of the frame before (as it was rendered)
// into `params`, and marks the history valid; without a previous frame, the history is marked
// invalid. Also counts the frames the picture has changed by motion alone
// (TemporalBlock.steady_frames); `weather_moves`: the scene's weather changes over time
// (weather_states), which no motion follows.
void link_previous(gpu::FrameParams& params, const gpu::FrameParams* previous,
                   bool weather_moves = false);

// The atmosphere of the scene's sky.* keys (Earth's defaults otherwise), in km
// (shared/atmosphere.h).
gpu::AtmosphereParams make_atmosphere_params(const Scene& scene);

// Sunlight (scene units) reaching the camera through the atmosphere: the sun's intensity times
// the transmittance toward it, fading as the sun's disc sinks below the horizon.
glm::vec3 sun_radiance_at_camera(const Scene& scene);

gpu::WeatherParams make_weather_params(const Scene& scene, uint32_t size);

// A shader switch (a row of NIMBUS_SWITCHES): the scene switch that sets a FrameParams flag.
struct SceneSwitch {
  const char* key;    // the scene key: "optimise.cheap_sampling"
  uint32_t flag;      // NIMBUS_OPT_CHEAP_SAMPLING
  const char* bench;  // its `nimbus bench` row; "" when not one of the thesis's optimisations
  bool& (*field)(Scene&);
  bool (*is_on)(const Scene&);
};
// Every switch, in NIMBUS_SWITCHES order (the thesis's optimisations first, in its order).
const std::vector<SceneSwitch>& scene_switches();
// FrameParams.flags of `scene`: the flag of every switch that is on.
uint32_t switch_flags(const Scene& scene);
// Whether `scene` names a genus profile table (clouds.profiles): FrameParams.profiles and the
// cloud trace's specialisation constant (CloudTraceSwitches.profiles) both follow it.
inline bool names_profiles(const Scene& scene) {
  return !scene.clouds.profiles.empty();
}

// Debug view names in NIMBUS_VIEW_* order (a name's position is its value): for --debug-view
// ("base-noise") and for menus ("base noise").
const std::vector<std::string>& debug_view_names();
const std::vector<std::string>& debug_view_labels();

// Unit vector for a compass heading (0 = north = -z, 90 = east = +x) and an elevation.
glm::vec3 compass_direction(float azimuth_deg, float elevation_deg);

}  // namespace nimbus
