// Cloud-genus profile tables (io/cloud_profiles.h) and their LUT (renderer/profile_lut.h) on the
// CPU: parsing and its errors, interpolation between points and between genera, the bake, and
// that the shipped classic table is the analytic gradients the shaders use without a table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/cloud_profiles.h"
#include "renderer/profile_lut.h"
#include "shared/cloud_math.h"

namespace nimbus {
namespace {

ProfileTable shipped(const std::string& name) {
  Scene s = scene_defaults();
  s.clouds.profiles = "profiles/" + name + ".json";
  return load_profile_table(s);
}

// A genus as JSON: points "h:d:e" triples.
std::string genus(const std::string& name, float type, const std::string& points) {
  return "{\"name\": \"" + name + "\", \"type\": " + std::to_string(type) + ", \"points\": [" +
         points + "]}";
}
std::string point(float h, float d, float e = 1) {
  return "{\"height\": " + std::to_string(h) + ", \"density\": " + std::to_string(d) +
         ", \"erosion\": " + std::to_string(e) + "}";
}
std::string table(const std::string& genera) {
  return "{\"genera\": [" + genera + "]}";
}

// A thin layer of height 0.1 whose bottom is at `at`: four points.
std::string layer(float at) {
  return point(at, 0) + "," + point(at + 0.02f, 1, 0.5f) + "," + point(at + 0.08f, 1, 0.5f) + "," +
         point(at + 0.1f, 0);
}

TEST(CloudProfiles, ShippedTablesParse) {
  EXPECT_EQ(shipped("classic").genera.size(), 3u);
  const ProfileTable g = shipped("genera");
  std::vector<std::string> names;
  for (const CloudGenus& c : g.genera) names.push_back(c.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"stratus", "stratocumulus", "altostratus", "altocumulus",
                                      "cumulus", "cumulus congestus", "cumulonimbus"}));
  EXPECT_EQ(shipped_profile_tables(), (std::vector<std::string>{"classic", "genera"}));
}

TEST(CloudProfiles, InterpolatesLinearlyBetweenPoints) {
  const ProfileTable t = parse_profile_table(
      table(genus("a", 0, point(0, 0, 0) + "," + point(0.4f, 1, 1) + "," + point(1, 0.5f, 0))),
      "t");
  EXPECT_FLOAT_EQ(sample_profile_table(t, 0, 0.1f).density, 0.25f);
  EXPECT_FLOAT_EQ(sample_profile_table(t, 0, 0.1f).erosion, 0.25f);
  EXPECT_FLOAT_EQ(sample_profile_table(t, 0, 0.7f).density, 0.75f);
  EXPECT_FLOAT_EQ(sample_profile_table(t, 0, 0.7f).erosion, 0.5f);
  EXPECT_FLOAT_EQ(sample_profile_table(t, 0.9f, 1.0f).density, 0.5f);  // one genus: every type
}

TEST(CloudProfiles, PointsMoveBetweenGeneraWithTheSameCount) {
  // A layer at 0.2 and one at 0.6: halfway, one layer at 0.4 (not two half-dense ones).
  const ProfileTable t = parse_profile_table(
      table(genus("low", 0, layer(0.2f)) + "," + genus("high", 1, layer(0.6f))), "t");
  EXPECT_NEAR(sample_profile_table(t, 0.5f, 0.45f).density, 1.0f, 1e-5);
  EXPECT_NEAR(sample_profile_table(t, 0.5f, 0.25f).density, 0.0f, 1e-5);
  EXPECT_NEAR(sample_profile_table(t, 0.5f, 0.65f).density, 0.0f, 1e-5);
  EXPECT_NEAR(sample_profile_table(t, 0.5f, 0.45f).erosion, 0.5f, 1e-5);
  // Beyond the first and last genus, the nearest one.
  EXPECT_NEAR(sample_profile_table(t, 0.0f, 0.25f).density, 1.0f, 1e-5);
}

TEST(CloudProfiles, ValuesBlendBetweenGeneraWithOtherCounts) {
  const ProfileTable t =
      parse_profile_table(table(genus("low", 0.2f, layer(0.2f)) + "," +
                                genus("flat", 0.6f, point(0, 0.5f) + "," + point(1, 0.5f))),
                          "t");
  EXPECT_NEAR(sample_profile_table(t, 0.4f, 0.25f).density, 0.75f, 1e-5);  // (1 + 0.5) / 2
  EXPECT_NEAR(sample_profile_table(t, 0.3f, 0.9f).density, 0.125f, 1e-5);  // (0 * 3 + 0.5) / 4
}

TEST(CloudProfiles, LutMatchesTheTableAtTexelCentresAndBetween) {
  const ProfileTable t = shipped("genera");
  const std::vector<uint8_t> lut = bake_profile_lut(t);
  ASSERT_EQ(lut.size(), size_t(k_profile_lut_width) * k_profile_lut_height * 4);
  for (uint32_t y = 0; y < k_profile_lut_height; y += 7)
    for (uint32_t x = 0; x < k_profile_lut_width; x += 5) {
      const float type = float(y) / (k_profile_lut_height - 1);
      const float h = float(x) / (k_profile_lut_width - 1);
      EXPECT_NEAR(sample_profile_lut(lut, type, h).density,
                  sample_profile_table(t, type, h).density, 0.5 / 255 + 1e-6);
      EXPECT_NEAR(sample_profile_lut(lut, type, h).erosion,
                  sample_profile_table(t, type, h).erosion, 0.5 / 255 + 1e-6);
    }
  // Halfway between two texels, the mean of both.
  const float h0 = 40.0f / 127, h1 = 41.0f / 127;
  EXPECT_NEAR(sample_profile_lut(lut, 1, (h0 + h1) / 2).density,
              (sample_profile_lut(lut, 1, h0).density + sample_profile_lut(lut, 1, h1).density) / 2,
              1e-5);
}

// With clouds.genus_type the LUT holds that genus alone: every row, so wherever the shaders'
// bilinear fetch falls between rows, it returns the table's own profile at the type (from the
// weather-type LUT, type 0.5 also takes row 32, which blends in cumulus's low layer).
TEST(CloudProfiles, AGenusTypeLutHoldsThatGenusAlone) {
  const ProfileTable t = shipped("genera");
  for (float type : {0.0f, 0.17f, 0.5f, 0.83f}) {
    const std::vector<uint8_t> lut = bake_profile_lut(t, type);
    for (uint32_t x = 0; x < k_profile_lut_width; ++x) {
      const float h = float(x) / (k_profile_lut_width - 1);  // texel centres
      const float exact = sample_profile_table(t, type, h).density;
      for (float row : {0.0f, type, 0.37f, 1.0f})
        EXPECT_NEAR(sample_profile_lut(lut, row, h).density, exact, 0.5 / 255 + 1e-6)
            << "type " << type << " height " << h << " read at " << row;
    }
  }
  const std::vector<uint8_t> weather = bake_profile_lut(t);
  EXPECT_GT(sample_profile_lut(weather, 0.5f, 0.1f).density, 0.01f);
  EXPECT_EQ(sample_profile_lut(bake_profile_lut(t, 0.5f), 0.5f, 0.1f).density, 0.0f);
}

TEST(CloudProfiles, ClassicTableIsTheAnalyticGradients) {
  const ProfileTable t = shipped("classic");
  const std::vector<uint8_t> lut = bake_profile_lut(t);
  double worst_table = 0, worst_lut = 0, sum_lut = 0;
  int n = 0;
  for (int y = 0; y <= 100; ++y)
    for (int x = 0; x <= 400; ++x) {
      const float type = y / 100.0f, h = x / 400.0f;
      const double exact = gpu::height_gradient(h, type);
      worst_table =
          std::max(worst_table, std::abs(sample_profile_table(t, type, h).density - exact));
      const double e = std::abs(sample_profile_lut(lut, type, h).density - exact);
      worst_lut = std::max(worst_lut, e);
      sum_lut += e;
      ++n;
    }
  EXPECT_LT(worst_table, 1e-5);  // the table itself: exact (the points move as the vec4s do)
  // The 128 x 64 LUT: bilinear between texels blunts the gradients' corners.
  EXPECT_LT(worst_lut, 0.1);
  EXPECT_LT(sum_lut / n, 0.005);
  std::printf("classic LUT vs analytic: max %.4f mean %.5f\n", worst_lut, sum_lut / n);
}

struct BadTable {
  std::string json, message;
};
class CloudProfilesBad : public ::testing::TestWithParam<BadTable> {};

TEST_P(CloudProfilesBad, IsOneClearError) {
  try {
    parse_profile_table(GetParam().json, "bad.json");
    FAIL() << "accepted " << GetParam().json;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind("bad.json", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
  }
}

std::string many(int n, bool genera) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    if (i) s += ",";
    s += genera ? genus(std::string("g").append(std::to_string(i)), i / 100.0f, layer(0.1f))
                : point(i / 100.0f, 0);
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Tables, CloudProfilesBad,
    ::testing::Values(
        BadTable{"{\"genera\": [", "invalid JSON"}, BadTable{"[]", "must be a JSON object"},
        BadTable{"{}", "missing field 'genera'"}, BadTable{table(""), "has 0 entries"},
        BadTable{table(many(17, true)), "has 17 entries, allowed 1 to 16"},
        BadTable{table(genus("a", 0, many(17, false))), "points: has 17 entries"},
        BadTable{table(genus("a", 0, point(0, 0))), "points: has 1 entries"},
        BadTable{table("{\"type\": 0, \"points\": []}"), "missing field 'name'"},
        BadTable{table("{\"name\": \"a\", \"points\": [" + point(0, 0) + "," + point(1, 0) + "]}"),
                 "(a): missing field 'type'"},
        BadTable{table(genus("a", 1.5f, layer(0))), "a).type: 1.5 is outside [0, 1]"},
        BadTable{table(genus("a", 0, point(0, 2) + "," + point(1, 0))),
                 "points[0].density: 2.0 is outside [0, 1]"},
        BadTable{table(genus("a", 0, point(0, 0) + "," + "{\"height\": 1, \"density\": 0}")),
                 "points[1]: missing field 'erosion'"},
        BadTable{table(genus("a", 0, point(0.5f, 0) + "," + point(0.2f, 0))),
                 "points[1]: heights must increase"},
        BadTable{table(genus("a", 0.5f, layer(0)) + "," + genus("b", 0.5f, layer(0))),
                 "genera[1] (b): types must increase"},
        BadTable{"{\"genera\": [], \"genra\": 1}", "unknown field 'genra'"}));

TEST(CloudProfiles, LoadsATableBesideTheSceneAndNamesAMissingOne) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "cloud_profiles_test";
  fs::create_directories(dir);
  std::ofstream(dir / "mine.json") << table(genus("only", 0.3f, layer(0.5f)));
  Scene s = scene_defaults();
  s.folder = dir;
  s.clouds.profiles = "mine.json";
  EXPECT_EQ(load_profile_table(s).genera.at(0).name, "only");
  s.clouds.profiles = "profiles/genera.json";  // not beside the scene: the shipped one
  EXPECT_EQ(load_profile_table(s).genera.size(), 7u);
  s.clouds.profiles = "missing.json";
  try {
    load_profile_table(s);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nimbus
