#include "renderer/phase_integral.h"

#include <array>
#include <mutex>

#include "shared/cloud_math.h"

namespace nimbus {
namespace {

float integrate_scale(float g, float silver_intensity, float silver_spread) {
  // 2 pi times the integral over cos theta in [-1, 1], by the midpoint rule on a grid that is
  // fine where the lobes peak (theta near 0): cos theta = 1 - 2 u^4 puts most points there.
  constexpr int k_points = 1 << 16;
  double integral = 0;
  for (int i = 0; i < k_points; ++i) {
    const double u = (i + 0.5) / k_points;
    const double cos_theta = 1.0 - 2.0 * u * u * u * u;
    const double dcos_du = 8.0 * u * u * u;
    integral +=
        gpu::cloud_phase(float(cos_theta), g, silver_intensity, silver_spread) * dcos_du / k_points;
  }
  return float(1.0 / (2.0 * gpu::k_pi * integral));
}

}  // namespace

float cloud_phase_scale(const Scene& scene) {
  // Frames call this every frame (the demo from its thread, renders from theirs): one
  // remembered result behind a lock.
  static std::mutex mutex;
  static std::array<float, 3> last_inputs{-1.0f, -1.0f, -1.0f};
  static float last_scale = 1.0f;
  const std::array<float, 3> inputs{scene.light.eccentricity, scene.light.silver_intensity,
                                    scene.light.silver_spread};
  std::lock_guard lock(mutex);
  if (inputs != last_inputs) {
    last_scale = integrate_scale(inputs[0], inputs[1], inputs[2]);
    last_inputs = inputs;
  }
  return last_scale;
}

}  // namespace nimbus
