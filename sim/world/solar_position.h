// SolarPosition: where the sun stands at a place, a day of the year and a
// local solar time, so that a course can say "run 1 at 9:00, runs 2 and 3 at
// 15:00" instead of giving angles. The usual approximation (Cooper's
// declination, hour angle 15 deg an hour from solar noon, no equation of time
// or refraction): within about a degree, which is all lighting needs.
#pragma once

namespace lagr::sim {

inline constexpr int kDefaultDayOfYear = 172;  // 21 June
// Lighting wants the sun at least this high (rad, 2 deg): lower, the light is
// dusk, which the renderer does not model.
inline constexpr double kMinLightingSunElevationRad = 0.034906585039886591;

struct SunAngles {
  double azimuth_rad = 0.0;    // direction to the sun, from east, CCW (as World's Lighting)
  double elevation_rad = 0.0;  // above the horizon; <= 0 at night
};

// latitude_deg in [-90, 90], day_of_year in [1, 366], solar_time_h in [0, 24).
SunAngles SolarPosition(double latitude_deg, int day_of_year, double solar_time_h);

}  // namespace lagr::sim
