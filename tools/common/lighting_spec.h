// The text of a lighting schedule given on a command line (`lagr course
// --lighting SPEC`, an experiment's `course_options.lighting`): one entry a
// run, separated by commas (the last entry holds for later runs); an entry is
// a local solar time `HH:MM` or sun angles `AZIMUTH/ELEVATION` in degrees
// (azimuth from east, CCW). This is the syntax alone, so that `lagr sweep`
// checks an experiment with the parser the course uses; the course turns a
// solar time into sun angles at its world's latitude
// (tools/course/lighting_option.h), where the sun's height is checked too.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lagr {

struct LightingSpecEntry {
  std::string text;                     // as given
  std::optional<double> solar_time_h;   // `HH:MM`; nullopt: the angles below
  double sun_azimuth_rad = 0.0;         // `AZIMUTH/ELEVATION`
  double sun_elevation_rad = 0.0;
};

// Throws ConfigError saying which entry is wrong and why, without naming the
// option (the caller does: "--lighting: ...", "file:line:col: course_options.lighting: ...").
std::vector<LightingSpecEntry> ParseLightingSpec(const std::string& spec);

// "HH:MM" (00:00 to 23:59) in hours; nullopt for anything else.
std::optional<double> ParseTimeOfDayH(const std::string& text);

// `AZIMUTH/ELEVATION` in degrees: `matched` false when `text` has not that
// form; `error` says what is out of range when it has.
struct SunAnglesText {
  bool matched = false;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
  std::string error;  // empty: valid
};
SunAnglesText ParseSunAnglesDeg(const std::string& text);

}  // namespace lagr
