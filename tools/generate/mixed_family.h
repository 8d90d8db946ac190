// The `mixed` family: two or three stages in a random order along one course
// -- a band of passable grass between impassable walls (the grass family's),
// a pocket (the cul-de-sac family's) and a fence across the straight line
// closed at one end by bushes (worlds/quick.yaml) -- each with its claims.
#pragma once

#include "tools/generate/course_family.h"

namespace lagr::generate {

class MixedFamily final : public CourseFamily {
 public:
  std::string name() const override { return "mixed"; }
  std::string summary() const override {
    return "two or three of: passable grass between impassable walls, a pocket, a fence closed at one end, in a "
           "random order";
  }
  GeneratedWorld Layout(uint64_t seed) const override;
};

}  // namespace lagr::generate
