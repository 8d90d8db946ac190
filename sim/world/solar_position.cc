#include "sim/world/solar_position.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lagr::sim {

SunAngles SolarPosition(double latitude_deg, int day_of_year, double solar_time_h) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double phi = latitude_deg * kDeg;
  const double declination = 23.44 * kDeg * std::sin(2.0 * std::numbers::pi * (284.0 + day_of_year) / 365.0);
  const double hour_angle = 15.0 * kDeg * (solar_time_h - 12.0);  // negative in the morning
  const double sin_el = std::sin(phi) * std::sin(declination) +
                        std::cos(phi) * std::cos(declination) * std::cos(hour_angle);
  // Azimuth from north, clockwise (east in the morning).
  const double azimuth_from_north = std::atan2(-std::sin(hour_angle), std::tan(declination) * std::cos(phi) -
                                                                           std::sin(phi) * std::cos(hour_angle));
  SunAngles s;
  s.elevation_rad = std::asin(std::clamp(sin_el, -1.0, 1.0));
  s.azimuth_rad = std::remainder(std::numbers::pi / 2 - azimuth_from_north, 2.0 * std::numbers::pi);
  return s;
}

}  // namespace lagr::sim
