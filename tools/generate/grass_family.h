// The `grass` family (worlds/tall-grass.yaml; the paper's §4.1 on grass that
// stereo calls an obstacle): a band of passable tall grass across the straight
// line, flanked by impassable vegetation -- brush, or tall grass too dense to
// drive that looks like the passable kind -- reaching the terrain's north edge
// and far south, so the way round is much longer than the way through. The
// band is also a stage of `mixed`.
#pragma once

#include "tools/generate/course_family.h"
#include "tools/generate/cul_de_sac_family.h"

namespace lagr::generate {

// The band: its west edge 12 to 18 m east of x0, 4 to 8 m deep; the walls
// reach y_max and 22 to 30 m south (above y_min + 6). Claims go into
// world.checks, among them that the way round is at least min_ratio times longer.
CourseStage AddGrassStage(GeneratedWorld& world, GeneratorRandom& random, double x0, double y_min, double y_max,
                          double min_ratio);

class GrassFamily final : public CourseFamily {
 public:
  std::string name() const override { return "grass"; }
  std::string summary() const override {
    return "passable tall grass across the straight line (an obstacle to stereo) between walls of impassable "
           "vegetation; the way round is long";
  }
  GeneratedWorld Layout(uint64_t seed) const override;
};

}  // namespace lagr::generate
