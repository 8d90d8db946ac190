#include "tools/course/lighting_option.h"

#include <numbers>

#include <fmt/format.h>

#include "tools/common/config_error.h"
#include "tools/common/lighting_spec.h"

namespace lagr::tools {

std::vector<sim::Lighting> ParseLightingOption(const std::string& spec, const sim::Course& course, int day_of_year,
                                               const std::string& option) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<LightingSpecEntry> entries;
  try {
    entries = ParseLightingSpec(spec);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", option, e.what()));
  }
  std::vector<sim::Lighting> out;
  for (const LightingSpecEntry& entry : entries) {
    sim::Lighting l = course.lighting;
    l.sun_azimuth_rad = entry.sun_azimuth_rad;
    l.sun_elevation_rad = entry.sun_elevation_rad;
    if (entry.solar_time_h) {
      const sim::SunAngles sun = sim::SolarPosition(course.origin_latitude_deg, day_of_year, *entry.solar_time_h);
      if (sun.elevation_rad < sim::kMinLightingSunElevationRad) {
        throw ConfigError(fmt::format("{}: '{}': the sun stands {:.1f} deg high then at latitude {:g} deg; "
                                      "lighting needs it at least {:g} deg above the horizon",
                                      option, entry.text, sun.elevation_rad / kDeg, course.origin_latitude_deg,
                                      sim::kMinLightingSunElevationRad / kDeg));
      }
      l.sun_azimuth_rad = sun.azimuth_rad;
      l.sun_elevation_rad = sun.elevation_rad;
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace lagr::tools
