// The occupied band (renderer/occupied_band.h): the heights of the shell the march crosses when
// a genus profile table says where cloud can be. Every height at which the GPU's bilinear fetch
// of the LUT can give a height gradient above 0 must lie in the band (else the march would cut
// cloud off), and the band must be as thin as the genus (else it buys nothing).
#include <gtest/gtest.h>

#include <algorithm>

#include "io/cloud_profiles.h"
#include "renderer/frame_params.h"
#include "renderer/occupied_band.h"
#include "renderer/profile_lut.h"
#include "shared/cloud_math.h"

namespace nimbus {
namespace {

ProfileTable table(const char* name) {
  Scene s;
  s.clouds.profiles = std::string("profiles/") + name + ".json";
  return load_profile_table(s);
}

// Every weather type on a grid finer than the LUT's rows (and every row itself), every height on
// a grid finer than its texels: where the sampled gradient is above 0, the band holds the height.
void expect_band_holds_every_sampled_cloud(const std::vector<uint8_t>& lut, const char* name) {
  const ProfileBands bands = profile_bands(lut);
  const HeightBand any = occupied_band(bands, -1.0f);
  for (int i = 0; i <= 630; ++i) {
    const float type = float(i) / 630.0f;
    const HeightBand band = occupied_band(bands, type);
    for (int j = 0; j <= 2540; ++j) {
      const float h = float(j) / 2540.0f;
      if (sample_profile_lut(lut, type, h).density <= 0.0f) continue;
      ASSERT_FALSE(band.empty()) << name << " type " << type << " height " << h;
      EXPECT_GE(h, band.bottom) << name << " type " << type;
      EXPECT_LE(h, band.top) << name << " type " << type;
      EXPECT_GE(h, any.bottom) << name << " any type";
      EXPECT_LE(h, any.top) << name << " any type";
    }
  }
}

TEST(OccupiedBand, HoldsEveryHeightTheLutGivesCloud) {
  for (const std::string& name : shipped_profile_tables())
    expect_band_holds_every_sampled_cloud(bake_profile_lut(table(name.c_str())), name.c_str());
  for (float type : {0.0f, 0.17f, 0.33f, 0.5f, 0.67f, 0.83f, 1.0f})
    expect_band_holds_every_sampled_cloud(bake_profile_lut(table("genera"), type), "genera");
}

// The genera table's thin layers get bands of their own thickness and one texel (1/127) either
// side, as the scene's LUT holds them for clouds.genus_type (scene_profile_lut): altocumulus
// 0.36-0.47, altostratus 0.44-0.55. The weather map's LUT blends genera between its rows (type
// 0.5 samples row 32 too, with 4.6% of cumulus's low layer), and its type can pick any genus: the
// whole shell.
TEST(OccupiedBand, IsAsThinAsTheGenus) {
  const ProfileTable genera = table("genera");
  const float texel = 1.0f / 127.0f;
  struct Layer {
    float type, bottom, top;
  };
  for (Layer l :
       {Layer{0.5f, 0.36f, 0.47f}, Layer{0.33f, 0.44f, 0.55f}, Layer{0.0f, 0.0f, 0.06f}}) {
    const HeightBand band = occupied_band(profile_bands(bake_profile_lut(genera, l.type)), l.type);
    EXPECT_NEAR(band.bottom, std::max(l.bottom - texel, 0.0f), 1.01f * texel) << l.type;
    EXPECT_NEAR(band.top, l.top + texel, 1.01f * texel) << l.type;
  }
  const ProfileBands weather = profile_bands(bake_profile_lut(genera));
  EXPECT_EQ(occupied_band(weather, 0.5f).bottom, 0.0f);
  const HeightBand any = occupied_band(weather, -1.0f);
  EXPECT_EQ(any.bottom, 0.0f);
  EXPECT_EQ(any.top, 1.0f);
}

// A type between two rows takes both rows' bands (the LUT blends them).
TEST(OccupiedBand, ATypeBetweenRowsJoinsBoth) {
  const ProfileBands bands = profile_bands(bake_profile_lut(table("genera")));
  const float row = 1.0f / float(k_profile_lut_height - 1);
  const HeightBand lower = occupied_band(bands, 20 * row), upper = occupied_band(bands, 21 * row);
  const HeightBand between = occupied_band(bands, 20.5f * row);
  EXPECT_EQ(between.bottom, std::min(lower.bottom, upper.bottom));
  EXPECT_EQ(between.top, std::max(lower.top, upper.top));
}

gpu::FrameParams shell_params() {
  Scene s = scene_defaults();
  s.clouds.bottom_km = 1;
  s.clouds.top_km = 11;
  s.camera.altitude_m = 1500;     // inside the shell, below the band
  s.march.max_distance_km = 400;  // far enough for a level ray to reach 5 km
  return make_frame_params(s, 64, 36, 0, 0);
}

// Without a band the march crosses the shell; a band narrows it to its heights (metres), with the
// shell's own ends kept exactly, and the adaptive steps' reference length follows the band.
TEST(OccupiedBand, NarrowsTheMarchToItsHeights) {
  gpu::FrameParams p = shell_params();
  EXPECT_EQ(p.clouds.march_bottom_m, p.clouds.bottom_m);
  EXPECT_EQ(p.clouds.march_top_m, p.clouds.top_m);
  const float shell_length = p.march.horizon_length_m;
  narrow_march(p, {.bottom = 0.0f, .top = 1.0f});
  EXPECT_EQ(p.clouds.march_bottom_m, p.clouds.bottom_m);
  EXPECT_EQ(p.clouds.march_top_m, p.clouds.top_m);
  EXPECT_EQ(p.march.horizon_length_m, shell_length);
  narrow_march(p, {.bottom = 0.4f, .top = 0.5f});
  EXPECT_FLOAT_EQ(p.clouds.march_bottom_m, 5000.0f);
  EXPECT_FLOAT_EQ(p.clouds.march_top_m, 6000.0f);
  EXPECT_EQ(p.clouds.bottom_m, 1000.0f);  // the shell itself (relative heights) stays
  EXPECT_LT(p.march.horizon_length_m, shell_length);
}

// A genus with no cloud at any height: an empty band, and a march of no length up or down.
TEST(OccupiedBand, AnEmptyGenusMarchesNothing) {
  ProfileTable t;
  t.genera.push_back({.name = "clear", .type = 0.0f, .points = {{0, 0, 1}, {1, 0, 1}}});
  const ProfileBands bands = profile_bands(bake_profile_lut(t));
  EXPECT_TRUE(occupied_band(bands, 0.3f).empty());
  EXPECT_TRUE(occupied_band(bands, -1.0f).empty());
  gpu::FrameParams p = shell_params();
  narrow_march(p, occupied_band(bands, 0.3f));
  EXPECT_EQ(p.clouds.march_bottom_m, p.clouds.march_top_m);
  for (float dir_y : {0.5f, -0.5f}) {
    const glm::vec2 span =
        gpu::march_interval(p.camera.altitude_m, dir_y, p.clouds.bottom_m, p.clouds.top_m,
                            p.clouds.march_bottom_m, p.clouds.march_top_m, p.march.max_distance_m);
    EXPECT_GE(span.x, span.y) << dir_y;
  }
}

// From inside a band above the shell's bottom, a ray just below the horizontal leaves the band
// through its bottom, passes under it and rises back into it (the ground curves away): the march
// goes on to the cut at max_distance past the shell's entry, as the shell's own march did. A
// steeper ray ends where it leaves the band's bottom; one from below starts at it.
TEST(OccupiedBand, ARayThatDipsUnderTheBandRisesBackIntoIt) {
  const float bottom = 1000, top = 11000, band_bottom = 4500, band_top = 5800, reach = 80000;
  const glm::vec2 grazing =
      gpu::march_interval(4550, -0.004f, bottom, top, band_bottom, band_top, reach);
  const glm::vec2 first_pass = gpu::shell_interval(4550, -0.004f, band_bottom, band_top);
  EXPECT_EQ(grazing.x, 0.0f);
  EXPECT_LT(first_pass.y, 30000.0f);  // it leaves the band's bottom within 30 km...
  EXPECT_FLOAT_EQ(grazing.y, reach);  // ...and is marched on to the cut
  const glm::vec2 steep =
      gpu::march_interval(4550, -0.3f, bottom, top, band_bottom, band_top, reach);
  EXPECT_NEAR(steep.y, 50.0f / 0.3f, 1.0f);
  const glm::vec2 up = gpu::march_interval(2000, 0.5f, bottom, top, band_bottom, band_top, reach);
  EXPECT_NEAR(up.x, 2500.0f / 0.5f, 10.0f);  // less the ground's curvature
  EXPECT_NEAR(up.y, 3800.0f / 0.5f, 10.0f);
}

// The scene's bands come from the LUT its shaders sample (scene_profile_lut, with its genus
// type), and only with optimise.occupied_band do they narrow its frames.
TEST(OccupiedBand, FollowsTheScenesTableGenusAndSwitch) {
  Scene s = scene_defaults();
  s.clouds.bottom_km = 1;
  s.clouds.top_km = 11;
  EXPECT_EQ(scene_profile_bands(s), nullptr);
  s.clouds.profiles = "profiles/genera.json";
  s.clouds.genus_type = 0.5f;
  const std::shared_ptr<const ProfileBands> bands = scene_profile_bands(s);
  ASSERT_NE(bands, nullptr);
  gpu::FrameParams p = make_frame_params(s, 64, 36, 0, 0);
  narrow_to_occupied_band(p, bands.get(), s);
  EXPECT_NEAR(p.clouds.march_bottom_m, 1000 + 10000 * (0.36f - 1 / 127.0f), 80.0f);
  EXPECT_NEAR(p.clouds.march_top_m, 1000 + 10000 * (0.47f + 1 / 127.0f), 80.0f);
  s.optimise.occupied_band = false;
  gpu::FrameParams off = make_frame_params(s, 64, 36, 0, 0);
  narrow_to_occupied_band(off, bands.get(), s);
  EXPECT_EQ(off.clouds.march_bottom_m, off.clouds.bottom_m);
  EXPECT_EQ(off.clouds.march_top_m, off.clouds.top_m);
}

}  // namespace
}  // namespace nimbus
