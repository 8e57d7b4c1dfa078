// Where the sun stands for a time of day, a day of the year and a latitude: NOAA's "General
// Solar Position Calculations" (NOAA Global Monitoring Laboratory), which take the declination
// and the equation of time from Spencer's Fourier series (J. W. Spencer, "Fourier series
// representation of the position of the sun", Search 2(5), 1971). Good to about a degree near
// the horizon (no refraction), much better above it: enough to light a cloudscape.
#pragma once

namespace nimbus {

struct SunPosition {
  float elevation_deg;  // above the horizon, -90 to 90
  float azimuth_deg;    // compass: 0 north, 90 east (Scene::sun.azimuth_deg's convention), 0 to 360
};

// `hours`: local mean solar time, 0 to 24 (12: the sun crosses the meridian, give or take the
// equation of time's quarter hour); `day_of_year`: 1 (1 January) to 365; `latitude_deg`: -90 to
// 90, north positive.
SunPosition solar_position(float hours, int day_of_year, float latitude_deg);

// "21 Mar" for day 80 (a year of 365 days).
const char* day_of_year_label(int day_of_year);

}  // namespace nimbus
