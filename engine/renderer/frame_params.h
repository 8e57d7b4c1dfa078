// Scene (user units) -> FrameParams (what the shaders read), on the CPU.
#pragma once

#include <cstdint>

#include "io/scene.h"
#include "shared/gpu_params.h"

namespace nimbus {

gpu::FrameParams make_frame_params(const Scene& scene, uint32_t width, uint32_t height,
                                   uint64_t frame, uint32_t debug_view);

gpu::WeatherParams make_weather_params(const Scene& scene, uint32_t size);

// Unit vector for a compass heading (0 = north = -z, 90 = east = +x) and an elevation.
glm::vec3 compass_direction(float azimuth_deg, float elevation_deg);

}  // namespace nimbus
