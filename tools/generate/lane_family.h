// The `lane` family, after the paper's Test 9 (Shneier et al. §4.1; worlds/
// lane.yaml): a mown lane kept a lane by bands of brush, perhaps splitting
// round an island, crosses a lane whose branch toward the goal turns and
// dead-ends in impassable grass and brush -- an end hidden from the crossing
// and reaches an open field with the goal across it. Mostly in dry colours,
// where vegetation and ground differ little in colour.
#pragma once

#include "tools/generate/course_family.h"

namespace lagr::generate {

class LaneFamily final : public CourseFamily {
 public:
  std::string name() const override { return "lane"; }
  std::string summary() const override {
    return "a lane between brush bands that crosses a lane whose branch toward the goal dead-ends out of sight, "
           "then an open field; mostly dry colours";
  }
  GeneratedWorld Layout(uint64_t seed) const override;
};

}  // namespace lagr::generate
