// The `barrier` family, after the paper's Test 7 (Shneier et al. §4.2; worlds/
// barrier.yaml): the straight line leads into a block of bushes that reaches
// the terrain's edge, through which the only way is a long winding corridor
// -- or none, the corridor ending in a pocket -- while a low orange fence,
// from the bushes back to near the start, hides the easy side: open ground
// and a road round the block's other end.
#pragma once

#include "tools/generate/course_family.h"

namespace lagr::generate {

class BarrierFamily final : public CourseFamily {
 public:
  std::string name() const override { return "barrier"; }
  std::string summary() const override {
    return "a tempting side (bushes with a long winding corridor, or a blocked one) on the straight line, an easy "
           "side (a road) behind a low fence";
  }
  GeneratedWorld Layout(uint64_t seed) const override;
};

}  // namespace lagr::generate
