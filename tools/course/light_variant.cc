#include "tools/course/light_variant.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "tools/common/config_error.h"
#include "tools/common/lighting_spec.h"
#include "tools/course/lighting_option.h"

namespace lagr::tools {

sim::Lighting LightVariant::Apply(const sim::Lighting& lighting) const {
  sim::Lighting l = lighting;
  if (shadows) l.shadows = *shadows;
  if (overcast) l.overcast = *overcast;
  if (sun) {
    l.sun_azimuth_rad = sun->azimuth_rad;
    l.sun_elevation_rad = sun->elevation_rad;
  }
  return l;
}

std::vector<LightVariant> ParseLightVariants(const std::string& list) {
  std::vector<LightVariant> out;
  std::stringstream entries(list);
  std::string entry;
  auto fail = [&](const std::string& what) {
    throw ConfigError(fmt::format("--light-variants: '{}': {} (give entries separated by commas, each world, or "
                                  "terms joined by '+': shadows, no-shadows, overcast, overcast=X, AZIMUTH/ELEVATION)",
                                  entry, what));
  };
  while (std::getline(entries, entry, ',')) {
    LightVariant v;
    v.name = entry;
    if (entry.empty()) fail("an empty entry");
    for (const LightVariant& earlier : out) {
      if (earlier.name == entry) fail("given twice");
    }
    if (entry != "world") {
      std::stringstream terms(entry);
      std::string term;
      while (std::getline(terms, term, '+')) {
        if (term == "shadows" || term == "no-shadows") {
          if (v.shadows) fail("shadows given twice");
          v.shadows = term == "shadows";
        } else if (term == "overcast" || term.starts_with("overcast=")) {
          if (v.overcast) fail("overcast given twice");
          v.overcast = 1.0;
          if (term != "overcast") {
            const std::string value = term.substr(term.find('=') + 1);
            std::size_t used = 0;
            double x = NAN;
            try {
              x = std::stod(value, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (used == 0 || used != value.size() || !(x >= 0.0 && x <= 1.0)) {
              fail(fmt::format("overcast '{}' is not a number in [0, 1]", value));
            }
            v.overcast = x;
          }
        } else if (const SunAnglesText sun = ParseSunAnglesDeg(term); sun.matched) {
          if (!sun.error.empty()) fail(sun.error);
          if (v.sun) fail("sun angles given twice");
          v.sun = sim::SunAngles{sun.azimuth_rad, sun.elevation_rad};
        } else {
          fail(term.empty() ? std::string("an empty term") : fmt::format("'{}' is not a lighting term", term));
        }
      }
      if (entry.back() == '+') fail("an empty term");
    }
    out.push_back(v);
  }
  if (out.empty()) fail("no entries");
  if (!list.empty() && list.back() == ',') {
    entry = list;
    fail("an empty entry");
  }
  return out;
}

std::string Describe(const sim::Lighting& l) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return fmt::format("sun {:.1f}/{:.1f} deg (azimuth/elevation), shadows {}, overcast {:g}, sky brightness {:g}",
                     l.sun_azimuth_rad / kDeg, l.sun_elevation_rad / kDeg, l.shadows ? "on" : "off", l.overcast,
                     l.sky_brightness);
}

}  // namespace lagr::tools
