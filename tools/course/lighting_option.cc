#include "tools/course/lighting_option.h"

#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "sim/world/solar_position.h"
#include "tools/common/config_error.h"

namespace lagr::tools {

std::vector<sim::Lighting> ParseLightingOption(const std::string& spec, const sim::Course& course, int day_of_year) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<sim::Lighting> out;
  std::stringstream entries(spec);
  std::string entry;
  auto fail = [&](const std::string& what) {
    throw ConfigError(fmt::format("--lighting: '{}': {} (give HH:MM or AZIMUTH/ELEVATION in degrees per run, "
                                  "separated by commas)", entry, what));
  };
  while (std::getline(entries, entry, ',')) {
    sim::Lighting l = course.lighting;
    if (entry.find(':') != std::string::npos) {
      const std::optional<double> hours = sim::ParseTimeOfDayH(entry);
      if (!hours) fail("not a time of day (00:00 to 23:59)");
      const sim::SunAngles sun = sim::SolarPosition(course.origin_latitude_deg, day_of_year, *hours);
      if (sun.elevation_rad < sim::kMinLightingSunElevationRad) {
        fail(fmt::format("the sun stands {:.1f} deg high then; lighting needs it at least {:g} deg above the horizon",
                         sun.elevation_rad / kDeg, sim::kMinLightingSunElevationRad / kDeg));
      }
      l.sun_azimuth_rad = sun.azimuth_rad;
      l.sun_elevation_rad = sun.elevation_rad;
    } else if (const SunAnglesText sun = ParseSunAnglesDeg(entry); sun.matched) {
      if (!sun.error.empty()) fail(sun.error);
      l.sun_azimuth_rad = sun.angles.azimuth_rad;
      l.sun_elevation_rad = sun.angles.elevation_rad;
    } else {
      fail("neither HH:MM nor AZIMUTH/ELEVATION");
    }
    out.push_back(l);
  }
  if (out.empty()) throw ConfigError("--lighting: no entries (give HH:MM or AZIMUTH/ELEVATION per run, separated by commas)");
  return out;
}

SunAnglesText ParseSunAnglesDeg(const std::string& text) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  SunAnglesText out;
  double azimuth_deg = 0, elevation_deg = 0;
  char sep = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &azimuth_deg, &sep, &elevation_deg, &extra) != 3 || sep != '/') {
    return out;
  }
  out.matched = true;
  if (!(azimuth_deg >= -360 && azimuth_deg <= 360)) {
    out.error = "azimuth outside [-360, 360] deg";
  } else if (!(elevation_deg > 0 && elevation_deg <= 90)) {
    out.error = "elevation outside (0, 90] deg";
  }
  out.angles = {azimuth_deg * kDeg, elevation_deg * kDeg};
  return out;
}

}  // namespace lagr::tools
