// Cloud shadows on the GPU (lavapipe in CI, validation and synchronization validation on): the
// ground under a cloud is darker than the open ground beside it, also under a thin genus whose
// band alone the shadow map marches, and under a full overcast the air around the sun does not
// glow (the aerial perspective is in the clouds' shadow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/gtc/packing.hpp>

#include "gpu_test_support.h"
#include "hdr_frame.h"
#include "io/image_writer.h"
#include "renderer/renderer.h"
#include "test_folder.h"

namespace nimbus {
namespace {
using testing::Hdr;
using testing::luminance;
using testing::render_hdr;
using testing::ValidationGuard;

// A camera 800 m up, below the layer, looking straight down; the sun high in the east. The
// weather image covers the ground east of the camera with cloud (x in [0, 2.5) km of its 5 km
// tile) and leaves the west open, so the image's right half lies under the cloud (its shadow
// reaches ~0.4 km west of it at this sun) and its left half in the open. The clouds themselves
// are above the camera, out of view.
Scene half_covered(const std::filesystem::path& folder) {
  const uint32_t w = 64, h = 4;
  std::vector<uint8_t> rgba;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      rgba.insert(rgba.end(), {uint8_t(x < w / 2 ? 255 : 0), 0, 128, 255});
  write_png(folder / "half.png", w, h, rgba);
  Scene s = default_scene();
  s.folder = folder;
  s.weather.image = "half.png";
  s.weather.period_km = 5;
  s.wind.skew_m = 0;
  s.camera.altitude_m = 800;
  s.camera.pitch_deg = -89;
  s.camera.fov_deg = 90;
  s.sun.elevation_deg = 80;
  s.sun.azimuth_deg = 90;
  s.sky.ground_albedo = 0.3f;
  s.march.max_distance_km = 5;  // the shadow map then spans 10 km: texels of ~125 m
  return s;
}

TEST(CloudShadow, GroundUnderACloudIsDarkerThanTheOpenGroundBesideIt) {
  ValidationGuard guard;
  Scene s = half_covered(fresh_test_folder("cloud_shadow"));
  const uint32_t w = 96, h = 54;
  const Hdr img = render_hdr(s, w, h);
  const double open = img.columns(0, w / 4), under = img.columns(3 * w / 4, w);
  ASSERT_TRUE(std::isfinite(open) && std::isfinite(under));
  EXPECT_GT(open, 0.0);
  EXPECT_LT(under, 0.5 * open) << "open ground " << open << ", under the cloud " << under;
  // The control: without clouds both sides are the same sunlit ground.
  s.clouds.coverage = 0;
  const Hdr bare = render_hdr(s, w, h);
  const double left = bare.columns(0, w / 4), right = bare.columns(3 * w / 4, w);
  EXPECT_NEAR(right / left, 1.0, 0.1) << left << " vs " << right;
  EXPECT_NEAR(left / open, 1.0, 0.1) << "the open ground is lit as if there were no clouds";
}

// A thin genus high in a tall shell: altocumulus fills 0.36-0.47 of a 1-11 km shell (4.6-5.7
// km). The shadow map marches only the band its genus can fill (optimise.occupied_band,
// renderer/occupied_band.h), so its 16 steps fall in the layer; the sun nearly overhead keeps
// the shadow's edge within 0.2 km of the cloud's. The ground under the cloud gets about as much
// light as with the whole shell marched, a coarse estimate (16 steps of 625 m: one well inside
// the layer, at 5.06 km, one at its top), 0.7% apart, but not the same light: the map did
// march another span. Checked by hand, a band 600 m too low lets 28% more light through.
TEST(CloudShadow, AThinGenusLayerShadesTheGroundThroughItsBand) {
  ValidationGuard guard;
  Scene s = half_covered(fresh_test_folder("cloud_shadow_band"));
  s.clouds.bottom_km = 1;
  s.clouds.top_km = 11;
  s.clouds.profiles = "profiles/genera.json";  // the shipped table
  s.clouds.genus_type = 0.5f;                  // altocumulus
  s.sun.elevation_deg = 88;
  s.clouds.extinction_per_km = 2;  // thin enough that the ground under it keeps some sun
  const uint32_t w = 96, h = 54;
  const Hdr band = render_hdr(s, w, h);
  s.optimise.occupied_band = false;
  const Hdr shell = render_hdr(s, w, h);
  const double open = band.columns(0, w / 4), under = band.columns(3 * w / 4, w);
  const double open_shell = shell.columns(0, w / 4), under_shell = shell.columns(3 * w / 4, w);
  std::printf("open %.4f, under %.4f with the band; open %.4f, under %.4f with the shell\n", open,
              under, open_shell, under_shell);
  ASSERT_GT(open, 0.0);
  EXPECT_LT(under, 0.75 * open);
  EXPECT_NEAR(under / under_shell, 1.0, 0.03) << "the band loses none of the layer's shadow";
  EXPECT_NE(under, under_shell) << "the shadow map marched the band, not the shell";
  EXPECT_NEAR(open_shell / open, 1.0, 0.01) << "the open ground is the same either way";
}

// Under a full stratus deck, facing the sun 20 degrees up: the sky around the sun's direction is
// no brighter than the deck a quarter turn away (the haze below the deck gets no direct sun).
TEST(CloudShadow, NoGlowAroundTheSunUnderAFullOvercast) {
  ValidationGuard guard;
  Scene s = default_scene();
  s.sun.elevation_deg = 20;
  s.sun.azimuth_deg = 40;
  s.camera.pitch_deg = 18;
  s.camera.yaw_deg = 40;
  s.clouds.coverage = 2;
  s.weather.coverage_bias = 1;
  s.weather.type_bias = -1;
  const Hdr toward = render_hdr(s, 48, 27);
  s.camera.yaw_deg = 130;
  const Hdr aside = render_hdr(s, 48, 27);
  const double at_sun = luminance(toward.at(24, 13)), away = luminance(aside.at(24, 13));
  ASSERT_GT(away, 0.0);
  EXPECT_LT(at_sun, 1.5 * away) << "toward the sun " << at_sun << ", a quarter turn away " << away;
}

}  // namespace
}  // namespace nimbus
