#include "tools/generate/course_frame.h"

#include <algorithm>
#include <cmath>

namespace lagr::generate {
namespace {

void ApplyAll(const CourseFrame& f, Polygon& polygon) {
  for (Point& p : polygon) p = f.Apply(p);
}

void ApplyAll(const CourseFrame& f, std::vector<Polygon>& polygons) {
  for (Polygon& p : polygons) ApplyAll(f, p);
}

}  // namespace

Point CourseFrame::Apply(const Point& p) const {
  const double x = p[0], y = mirror ? -p[1] : p[1];
  switch (quarter_turns % 4) {
    case 1: return {-y, x};
    case 2: return {-x, -y};
    case 3: return {y, -x};
    default: return {x, y};
  }
}

double CourseFrame::ApplyHeadingDeg(double heading_deg) const {
  double h = (mirror ? -heading_deg : heading_deg) + 90.0 * (quarter_turns % 4);
  h = std::fmod(h, 360.0);
  if (h > 180.0) h -= 360.0;
  if (h <= -180.0) h += 360.0;
  return h;
}

void CourseFrame::Apply(GeneratedWorld& world) const {
  WorldSpec& s = world.spec;
  const Point a = Apply(s.min), b = Apply(s.max);
  s.min = {std::min(a[0], b[0]), std::min(a[1], b[1])};
  s.max = {std::max(a[0], b[0]), std::max(a[1], b[1])};
  for (RampSpec& r : s.ramps) {
    r.start = Apply(r.start);
    r.heading_deg = ApplyHeadingDeg(r.heading_deg);
  }
  for (RegionSpec& r : s.regions) ApplyAll(*this, r.polygon);
  for (PatchSpec& v : s.vegetation) ApplyAll(*this, v.polygon);
  for (ObstacleSpec& o : s.obstacles) {
    o.position = Apply(o.position);
    o.from = Apply(o.from);
    o.to = Apply(o.to);
    o.yaw_deg = ApplyHeadingDeg(o.yaw_deg);
  }
  s.course.start = Apply(s.course.start);
  s.course.goal = Apply(s.course.goal);
  s.course.start_yaw_deg = ApplyHeadingDeg(s.course.start_yaw_deg);
  for (FeatureCheck& check : world.checks) {
    std::visit(
        [this](auto& c) {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, FasterWay>) {
            ApplyAll(*this, c.fast_way);
            ApplyAll(*this, c.slow_way);
          } else if constexpr (std::is_same_v<T, DeadEnd>) {
            ApplyAll(*this, c.branch);
            ApplyAll(*this, c.mouth);
            c.end = Apply(c.end);
          } else if constexpr (std::is_same_v<T, StraightLineInto>) {
            c.from = Apply(c.from);
            ApplyAll(*this, c.area);
          } else if constexpr (std::is_same_v<T, SightBlocked>) {
            c.from = Apply(c.from);
            c.to = Apply(c.to);
          } else {
            c.at = Apply(c.at);
          }
        },
        check);
  }
}

}  // namespace lagr::generate
