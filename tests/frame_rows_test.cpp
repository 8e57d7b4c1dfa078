// Where the frame's passes split at the horizon (passes/frame_rows.h), against every pixel's own
// ray: no row the cheaper pipelines draw may need the code they lack, and the split lies close
// to where that stops being true.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "io/scene.h"
#include "passes/frame_rows.h"
#include "renderer/frame_params.h"

namespace nimbus {
namespace {

// The ray through pixel (x, y), as shared/sky.glsl's camera_ray makes it.
glm::vec3 pixel_ray(const gpu::CameraBlock& c, uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
  const float ndc_x = (float(x) + 0.5f) / float(w) * 2.0f - 1.0f;
  const float ndc_y = (float(y) + 0.5f) / float(h) * 2.0f - 1.0f;
  return glm::normalize(c.forward + ndc_x * c.tan_half_fov_x * c.right -
                        ndc_y * c.tan_half_fov_y * c.up);
}

// Whether the ray `dir` from the camera meets the shell as the trace asks it (cloud_trace.glsl,
// cloud_march_span): about the Earth's centre under the world's origin.
bool meets_shell(const gpu::FrameParams& p, glm::vec3 dir) {
  const glm::dvec3 centred =
      glm::dvec3(p.camera.position) + glm::dvec3(0.0, gpu::k_earth_radius_m, 0.0);
  const double altitude = glm::length(centred) - gpu::k_earth_radius_m;
  const float dir_y = float(glm::dot(glm::dvec3(dir), glm::normalize(centred)));
  gpu::vec2 span = gpu::shell_interval(float(altitude), dir_y, p.clouds.bottom_m, p.clouds.top_m);
  return span.y > span.x;
}

gpu::FrameParams frame_of(float pitch_deg, float altitude_m, uint32_t w, uint32_t h,
                          float east_km = 0, float yaw_deg = 0) {
  Scene scene = default_scene();
  scene.camera.pitch_deg = pitch_deg;
  scene.camera.altitude_m = altitude_m;
  scene.camera.east_km = east_km;
  scene.camera.yaw_deg = yaw_deg;
  return make_frame_params(scene, w, h, 0, NIMBUS_VIEW_NONE);
}

constexpr uint32_t kW = 320, kH = 180;

TEST(FrameRows, RowsAboveTheGroundRowAllPointUp) {
  for (float pitch : {-60.0f, -20.0f, -2.0f, 0.0f, 5.0f, 20.0f, 45.0f}) {
    const gpu::FrameParams p = frame_of(pitch, 1000.0f, kW, kH);
    const uint32_t first = first_ground_row(p.camera, kH);
    uint32_t first_down = kH;
    for (uint32_t y = 0; y < kH && first_down == kH; ++y)
      for (uint32_t x = 0; x < kW; ++x)
        if (pixel_ray(p.camera, x, y, kW, kH).y < 0.0f) {
          first_down = y;
          break;
        }
    EXPECT_LE(first, first_down) << "pitch " << pitch;
    // Tight: at most a couple of rows of sky go to the ground's pipeline.
    EXPECT_GE(first + 3, first_down) << "pitch " << pitch;
  }
}

TEST(FrameRows, NoRayFromTheCloudlessRowOnMeetsTheCloudLayer) {
  // Under the layer, in it and above it (6 km: at a pitch of 28.5 degrees only the rays at the
  // middle of the bottom row meet the cloud tops, which judging a row by its ends would miss).
  for (float pitch : {-60.0f, -20.0f, -2.0f, 0.0f, 5.0f, 20.0f, 28.5f, 45.0f}) {
    for (float altitude : {2.0f, 500.0f, 1000.0f, 3000.0f, 6000.0f}) {
      const gpu::FrameParams p = frame_of(pitch, altitude, kW, kH);
      const uint32_t first = first_cloudless_row(p, kH);
      for (uint32_t y = first; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x)
          ASSERT_FALSE(meets_shell(p, pixel_ray(p.camera, x, y, kW, kH)))
              << "pitch " << pitch << ", altitude " << altitude << ": pixel " << x << ", " << y;
      // Tight: a row a few above the split has a ray that meets the layer.
      if (first > 3 && first < kH) {
        bool meets = false;
        for (uint32_t x = 0; x < kW; ++x)
          meets = meets || meets_shell(p, pixel_ray(p.camera, x, first - 4, kW, kH));
        EXPECT_TRUE(meets) << "pitch " << pitch << ", altitude " << altitude;
      }
    }
  }
}

// Off the origin the vertical of the Earth's centre under it tilts by d / R and the camera stands
// d^2 / 2R higher above that sphere: looking away from the origin, rays a little below the
// camera's horizontal still meet the shell. The split keeps every row that holds one.
TEST(FrameRows, ACameraOffTheOriginKeepsTheRowsThatMeetTheShell) {
  for (float east_km : {20.0f, 100.0f, 300.0f})
    for (float yaw : {0.0f, 90.0f, 270.0f})
      for (float pitch : {-10.0f, -2.0f, 0.0f, 5.0f}) {
        const gpu::FrameParams p = frame_of(pitch, 50.0f, kW, kH, east_km, yaw);
        const uint32_t first = first_cloudless_row(p, kH);
        for (uint32_t y = first; y < kH; ++y)
          for (uint32_t x = 0; x < kW; ++x)
            ASSERT_FALSE(meets_shell(p, pixel_ray(p.camera, x, y, kW, kH)))
                << east_km << " km east, yaw " << yaw << ", pitch " << pitch << ": pixel " << x
                << ", " << y;
      }
}

TEST(FrameRows, TheDefaultViewClearsItsGround) {
  const Scene scene = default_scene();
  const gpu::FrameParams p = frame_of(scene.camera.pitch_deg, scene.camera.altitude_m, kW, kH);
  const uint32_t first = first_cloudless_row(p, kH);
  EXPECT_GT(first, kH / 3);
  EXPECT_LT(first, kH);
}

TEST(FrameRows, ACameraInOrAboveTheLayerSplitsNothing) {
  const Scene scene = default_scene();
  const float inside = (scene.clouds.bottom_km + scene.clouds.top_km) * 0.5f * 1000.0f;
  const float above = scene.clouds.top_km * 1000.0f + 1500.0f;
  for (float altitude : {inside, above})
    for (float pitch : {-60.0f, 0.0f, 28.5f})
      EXPECT_EQ(first_cloudless_row(frame_of(pitch, altitude, kW, kH), kH), kH)
          << "altitude " << altitude << ", pitch " << pitch;
}

TEST(FrameRows, ARollingCameraSplitsNothing) {
  gpu::FrameParams p = frame_of(0.0f, 1000.0f, kW, kH);
  p.camera.right = glm::normalize(glm::vec3(1.0f, 0.1f, 0.0f));
  EXPECT_EQ(first_ground_row(p.camera, kH), 0u);
  EXPECT_EQ(first_cloudless_row(p, kH), kH);
}

TEST(FrameRows, WholeTilesRoundDown) {
  EXPECT_EQ(whole_tiles(0), 0u);
  EXPECT_EQ(whole_tiles(NIMBUS_TILE - 1), 0u);
  EXPECT_EQ(whole_tiles(3 * NIMBUS_TILE + 1), 3u * NIMBUS_TILE);
}

}  // namespace
}  // namespace nimbus
