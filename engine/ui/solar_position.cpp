#include "ui/solar_position.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nimbus {

SunPosition solar_position(float hours, int day_of_year, float latitude_deg) {
  constexpr double pi = 3.14159265358979323846, deg = pi / 180.0;
  // The fractional year, radians.
  const double g = 2.0 * pi / 365.0 * (day_of_year - 1 + (hours - 12.0) / 24.0);
  // Equation of time, minutes; declination, radians (Spencer's series as NOAA gives them).
  const double eqtime = 229.18 * (0.000075 + 0.001868 * std::cos(g) - 0.032077 * std::sin(g) -
                                  0.014615 * std::cos(2 * g) - 0.040849 * std::sin(2 * g));
  const double decl = 0.006918 - 0.399912 * std::cos(g) + 0.070257 * std::sin(g) -
                      0.006758 * std::cos(2 * g) + 0.000907 * std::sin(2 * g) -
                      0.002697 * std::cos(3 * g) + 0.00148 * std::sin(3 * g);
  const double true_solar_min = hours * 60.0 + eqtime;
  const double hour_angle = (true_solar_min / 4.0 - 180.0) * deg;  // 0 at true solar noon
  const double lat = latitude_deg * deg;
  const double cos_zenith = std::clamp(
      std::sin(lat) * std::sin(decl) + std::cos(lat) * std::cos(decl) * std::cos(hour_angle), -1.0,
      1.0);
  const double elevation = 90.0 - std::acos(cos_zenith) / deg;
  // Azimuth from north toward east: the sun's direction projected on the horizon (east, north).
  const double east = -std::sin(hour_angle) * std::cos(decl);
  const double north =
      std::cos(lat) * std::sin(decl) - std::sin(lat) * std::cos(decl) * std::cos(hour_angle);
  double azimuth = std::atan2(east, north) / deg;
  if (azimuth < 0) azimuth += 360.0;
  return {float(elevation), float(azimuth)};
}

const char* day_of_year_label(int day_of_year) {
  static const char* months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                 "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  static const int lengths[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  static char label[16];
  int d = std::clamp(day_of_year, 1, 365);
  int m = 0;
  while (d > lengths[m]) d -= lengths[m++];
  std::snprintf(label, sizeof label, "%d %s", d, months[m]);
  return label;
}

}  // namespace nimbus
