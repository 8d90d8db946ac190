#include "tests/sim/polygon_test_helpers.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace lagr::sim::testing {

Polygon WavyCircle(int points, double radius_m, const Eigen::Vector2d& centre_m) {
  Polygon p;
  p.vertices_m.reserve(static_cast<size_t>(points));
  for (int k = 0; k < points; ++k) {
    const double a = 2.0 * std::numbers::pi * k / points;
    const double r = radius_m * (1.0 + 0.08 * std::sin(37.0 * a));
    p.vertices_m.emplace_back(centre_m.x() + r * std::cos(a), centre_m.y() + r * std::sin(a));
  }
  return p;
}

std::string PointListYaml(const Polygon& polygon) {
  std::string out = "[";
  for (size_t k = 0; k < polygon.vertices_m.size(); ++k) {
    const Eigen::Vector2d& v = polygon.vertices_m[k];
    out += fmt::format("{}[{}, {}]", k == 0 ? "" : ", ", v.x(), v.y());
  }
  return out + "]";
}

}  // namespace lagr::sim::testing
