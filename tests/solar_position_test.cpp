// The demo's time-of-day sun against values any almanac gives: the noon sun overhead on the
// equator at the equinox, the solstice noon height at 52 degrees north (90 - 52 + 23.44), a
// sunrise in the east near 6 h at the equinox, the afternoon sun in the west.
#include <gtest/gtest.h>

#include "ui/solar_position.h"

namespace nimbus {
namespace {

// The highest elevation over the day (searched in 1-minute steps) and the time and azimuth of it.
struct Noon {
  float hours, elevation, azimuth;
};
Noon highest(int day, float latitude) {
  Noon best{0, -100, 0};
  for (int minute = 0; minute < 24 * 60; ++minute) {
    const float h = float(minute) / 60.0f;
    SunPosition p = solar_position(h, day, latitude);
    if (p.elevation_deg > best.elevation) best = {h, p.elevation_deg, p.azimuth_deg};
  }
  return best;
}

constexpr int k_march_equinox = 79;   // 20 March
constexpr int k_june_solstice = 172;  // 21 June

TEST(SolarPosition, NoonAtTheEquinoxOnTheEquatorIsOverhead) {
  Noon n = highest(k_march_equinox, 0);
  EXPECT_GT(n.elevation, 89.5f);
  // The equation of time in March: the sun crosses the meridian about 7 minutes after 12:00.
  EXPECT_NEAR(n.hours, 12.12f, 0.05f);
  // At 12:00 itself the sun is those 7 minutes (1.9 degrees of hour angle) short of overhead.
  EXPECT_NEAR(solar_position(12, k_march_equinox, 0).elevation_deg, 88.0f, 0.3f);
}

TEST(SolarPosition, SolsticeNoonAtFiftyTwoNorth) {
  Noon n = highest(k_june_solstice, 52);
  EXPECT_NEAR(n.elevation, 90.0f - 52.0f + 23.44f, 0.1f);
  EXPECT_NEAR(n.azimuth, 180.0f, 1.0f);        // due south
  Noon south = highest(k_june_solstice, -52);  // winter there: low in the north
  EXPECT_NEAR(south.elevation, 90.0f - 52.0f - 23.44f, 0.1f);
  EXPECT_TRUE(south.azimuth < 1.0f || south.azimuth > 359.0f) << south.azimuth;
}

TEST(SolarPosition, EquinoxSunRisesInTheEastAndSetsInTheWest) {
  SunPosition rise = solar_position(6.1f, k_march_equinox, 45);
  EXPECT_NEAR(rise.elevation_deg, 0.0f, 1.0f);
  EXPECT_NEAR(rise.azimuth_deg, 90.0f, 2.0f);
  SunPosition afternoon = solar_position(16, k_march_equinox, 45);
  EXPECT_GT(afternoon.elevation_deg, 10.0f);
  EXPECT_GT(afternoon.azimuth_deg, 180.0f);
  EXPECT_LT(afternoon.azimuth_deg, 270.0f);
  EXPECT_LT(solar_position(0, k_march_equinox, 45).elevation_deg, -40.0f);  // midnight
}

TEST(SolarPosition, DayLabels) {
  EXPECT_STREQ(day_of_year_label(1), "1 Jan");
  EXPECT_STREQ(day_of_year_label(80), "21 Mar");
  EXPECT_STREQ(day_of_year_label(365), "31 Dec");
}

}  // namespace
}  // namespace nimbus
