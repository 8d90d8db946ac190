// LightVariant: a named change of a run's lighting (sim/world/world.h
// Lighting), under which a drive's camera ticks are rendered a second time at
// the same true camera poses (CourseSimulationOptions::light_variants), so a
// learner can be scored on the same drive under another light
// (`lagr eval --fixed-drive --light-variants`, docs/evaluation.md).
//
// `--light-variants LIST`: entries separated by commas, each one or more
// terms joined by '+', applied to the run's own lighting:
//   world        the run's lighting unchanged (alone: a check, it renders
//                the drive's own images again)
//   shadows      shadows on (the run's sun)        no-shadows  shadows off
//   overcast     overcast 1 (all of the sun's direct light scattered into
//                the sky's)                        overcast=X  overcast X in [0, 1]
//   AZ/EL        the sun at azimuth AZ (from east, CCW) and elevation EL, in degrees
// e.g. `world,shadows,overcast,200/25+shadows`. The entry's text is its name.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/world/solar_position.h"
#include "sim/world/world.h"

namespace lagr::tools {

struct LightVariant {
  std::string name;                // the entry as given
  std::optional<bool> shadows;     // none: the run's
  std::optional<double> overcast;  // none: the run's
  std::optional<sim::SunAngles> sun;

  // `lighting` (a run's) with this variant's changes.
  sim::Lighting Apply(const sim::Lighting& lighting) const;
};

// Throws ConfigError naming --light-variants and the entry that is wrong
// (unknown term, a term twice, contradicting terms, a duplicate entry).
std::vector<LightVariant> ParseLightVariants(const std::string& list);

// A lighting in words, for reports: "sun 137.5/51.6 deg, shadows, overcast 0".
std::string Describe(const sim::Lighting& lighting);

}  // namespace lagr::tools
