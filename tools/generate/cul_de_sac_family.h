// The `cul-de-sac` family (worlds/cul-de-sac.yaml): a pocket walled by bushes
// on the straight line, open toward the start, closed at its far end, which
// shows as closed only from close up. The pocket is also a stage of `mixed`.
#pragma once

#include "tools/generate/course_family.h"
#include "tools/generate/generator_random.h"
#include "tools/generate/scenery.h"

namespace lagr::generate {

// A stage of a course along the line y = 0 from x0 to x_end.
struct CourseStage {
  double x_end = 0.0;
  std::vector<Zone> zones;  // open ground it leaves for scenery
  std::string layout;       // its drawn sizes, for the header
};

// The pocket: mouth 8 to 14 m east of x0 (the straight line runs into it),
// 12 to 22 m deep, 5 to 8 m wide; within |y| <= 15. Its claims go into world.checks.
CourseStage AddPocketStage(GeneratedWorld& world, GeneratorRandom& random, double x0, double y_min, double y_max);

class CulDeSacFamily final : public CourseFamily {
 public:
  std::string name() const override { return "cul-de-sac"; }
  std::string summary() const override {
    return "a pocket walled by bushes on the straight line, open toward the start, closed at its far end";
  }
  GeneratedWorld Layout(uint64_t seed) const override;
};

}  // namespace lagr::generate
