#include "tools/common/lighting_spec.h"

#include <cstdio>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr {

std::vector<LightingSpecEntry> ParseLightingSpec(const std::string& spec) {
  std::vector<LightingSpecEntry> out;
  std::stringstream entries(spec);
  std::string entry;
  auto fail = [&](const std::string& what) {
    throw ConfigError(fmt::format("'{}': {} (give HH:MM or AZIMUTH/ELEVATION in degrees per run, separated by commas)",
                                  entry, what));
  };
  while (std::getline(entries, entry, ',')) {
    LightingSpecEntry e;
    e.text = entry;
    if (entry.find(':') != std::string::npos) {
      e.solar_time_h = ParseTimeOfDayH(entry);
      if (!e.solar_time_h) fail("not a time of day (00:00 to 23:59)");
    } else if (const SunAnglesText sun = ParseSunAnglesDeg(entry); sun.matched) {
      if (!sun.error.empty()) fail(sun.error);
      e.sun_azimuth_rad = sun.azimuth_rad;
      e.sun_elevation_rad = sun.elevation_rad;
    } else {
      fail("neither HH:MM nor AZIMUTH/ELEVATION");
    }
    out.push_back(e);
  }
  if (out.empty()) throw ConfigError("no entries (give HH:MM or AZIMUTH/ELEVATION per run, separated by commas)");
  return out;
}

std::optional<double> ParseTimeOfDayH(const std::string& text) {
  int hours = -1, minutes = -1;
  char colon = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &hours, &colon, &minutes, &extra) != 3 || colon != ':' || hours < 0 ||
      hours > 23 || minutes < 0 || minutes > 59) {
    return std::nullopt;
  }
  return hours + minutes / 60.0;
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
  out.azimuth_rad = azimuth_deg * kDeg;
  out.elevation_rad = elevation_deg * kDeg;
  return out;
}

}  // namespace lagr
