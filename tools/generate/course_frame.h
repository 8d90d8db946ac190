// CourseFrame: one of the eight symmetries of the square (quarter turns and a
// mirror) taking a family's layout, drawn with the course running east and the
// easy side to the south, to the world: the course may run any of four ways
// and the easy side lie either hand, while the terrain stays axis-aligned (a
// layout whose bushes reach the terrain's edge keeps them there).
#pragma once

#include "tools/generate/course_family.h"

namespace lagr::generate {

struct CourseFrame {
  int quarter_turns = 0;  // 0..3, counter-clockwise
  bool mirror = false;    // north <-> south before turning

  Point Apply(const Point& p) const;
  double ApplyHeadingDeg(double heading_deg) const;
  // Every point, heading and the extent of `world` (spec and claims).
  void Apply(GeneratedWorld& world) const;
};

}  // namespace lagr::generate
