// Scene (user units) -> FrameParams (what the shaders read), on the CPU.
#pragma once

#include <cstdint>

#include "io/scene.h"
#include "shared/gpu_params.h"

namespace nimbus {

// `scene` as it stands at `frame` (scene_at_frame). The previous-frame fields describe this
// frame's own camera until link_previous() fills them in.
gpu::FrameParams make_frame_params(const Scene& scene, uint32_t width, uint32_t height,
                                   uint64_t frame, uint32_t debug_view);

// Copies the camera and wind of the frame before (as it was rendered) into `params`, and marks
// the history valid; without a previous frame, the history is marked invalid.
void link_previous(gpu::FrameParams& params, const gpu::FrameParams* previous);

gpu::WeatherParams make_weather_params(const Scene& scene, uint32_t size);

// Unit vector for a compass heading (0 = north = -z, 90 = east = +x) and an elevation.
glm::vec3 compass_direction(float azimuth_deg, float elevation_deg);

}  // namespace nimbus
