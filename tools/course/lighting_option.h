// `lagr course --lighting SPEC`: a lighting schedule on the command line, in
// place of the world's `course.lighting`. SPEC is one entry a run, separated
// by commas (the last entry holds for later runs); an entry is a local solar
// time `HH:MM` (at the world origin's latitude, on `day_of_year`, 21 June
// unless given) or sun angles `AZIMUTH/ELEVATION` in degrees (azimuth
// from east, CCW); the syntax is tools/common/lighting_spec.h's. Sky,
// overcast and shadows stay the course's own (`--shadows` sets the last).
//   --lighting 09:00,15:00      run 1 in the morning, runs 2 and later in the afternoon
#pragma once

#include <string>
#include <vector>

#include "sim/world/solar_position.h"
#include "sim/world/world.h"

namespace lagr::tools {

// Throws ConfigError naming `option` (what the user gave the spec as) and the
// entry that is wrong.
std::vector<sim::Lighting> ParseLightingOption(const std::string& spec, const sim::Course& course,
                                               int day_of_year = sim::kDefaultDayOfYear,
                                               const std::string& option = "--lighting");

}  // namespace lagr::tools
