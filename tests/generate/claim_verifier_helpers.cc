#include "tests/generate/claim_verifier_helpers.h"

#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "sim/world/polygon.h"
#include "sim/world/world_loader.h"

namespace lagr::generate {


namespace {

constexpr double kClearance_m = sim::kStartGoalClearance_m;
constexpr double kSameLength_m = 0.5;  // two path lengths this close are the same way

Eigen::Vector2d V(const Point& p) { return {p[0], p[1]}; }

std::vector<sim::Polygon> ToSimAll(const std::vector<Polygon>& polygons) {
  std::vector<sim::Polygon> out;
  for (const Polygon& p : polygons) out.push_back(ToSim(p));
  return out;
}

std::string Length(const std::optional<double>& l) { return l ? fmt::format("{:.1f} m", *l) : "no way"; }

std::optional<double> Shortest(const sim::TrueMap& truth, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                               const std::vector<sim::Polygon>& blocked = {}) {
  return sim::TrueShortestPathLength(truth, from, to, kClearance_m, blocked);
}

ClaimResult Verify(const FasterWay& c, const sim::World& w, const sim::TrueMap& truth) {
  const auto all = Shortest(truth, w.course.start_m, w.course.goal_m);
  const auto fast = Shortest(truth, w.course.start_m, w.course.goal_m, ToSimAll(c.slow_way));
  const auto slow = Shortest(truth, w.course.start_m, w.course.goal_m, ToSimAll(c.fast_way));
  ClaimResult r;
  r.detail = fmt::format("shortest {}, fast way {}, slow way {}", Length(all), Length(fast), Length(slow));
  if (!all || !fast) return r;
  const bool fast_is_shortest = std::abs(*fast - *all) <= kSameLength_m;
  const bool slower = !slow || *slow >= c.min_ratio * *fast;
  if (slow) r.detail += fmt::format(" (ratio {:.2f}, at least {:.2f})", *slow / *fast, c.min_ratio);
  r.holds = fast_is_shortest && slower;
  return r;
}

ClaimResult Verify(const DeadEnd& c, const sim::World& w, const sim::TrueMap& truth) {
  const auto to_end = Shortest(truth, w.course.start_m, V(c.end));
  const auto all = Shortest(truth, w.course.start_m, w.course.goal_m);
  const auto without = Shortest(truth, w.course.start_m, w.course.goal_m, std::vector<sim::Polygon>{ToSim(c.branch)});
  const auto out_without_mouth = Shortest(truth, V(c.end), w.course.goal_m, std::vector<sim::Polygon>{ToSim(c.mouth)});
  ClaimResult r;
  r.detail = fmt::format("start to its end {}, to the goal {}, {} with it closed, from its end with the mouth closed {}",
                         Length(to_end), Length(all), Length(without), Length(out_without_mouth));
  r.holds = to_end && all && without && std::abs(*without - *all) <= kSameLength_m && !out_without_mouth;
  return r;
}

ClaimResult Verify(const StraightLineInto& c, const sim::World& w, const sim::TrueMap& truth) {
  const sim::Polygon area = ToSim(c.area);
  const Eigen::Vector2d from = V(c.from), to = w.course.goal_m;
  const double length = (to - from).norm();
  ClaimResult r;
  for (double s = 0.0; s <= length; s += 0.05) {
    const Eigen::Vector2d p = from + (to - from) * (s / length);
    if (sim::PointInPolygon(area, p)) {
      r.holds = true;
      r.detail = fmt::format("enters it {:.1f} m from ({:g}, {:g})", s, from.x(), from.y());
      return r;
    }
    if (truth.TrueClassAt(p.x(), p.y()) != sim::TrueClass::kGround) {
      r.detail = fmt::format("meets an obstacle at ({:.2f}, {:.2f}), {:.1f} m from ({:g}, {:g}), before it", p.x(),
                             p.y(), s, from.x(), from.y());
      return r;
    }
  }
  r.detail = "never enters it";
  return r;
}

ClaimResult Verify(const SightBlocked& c, const sim::World&, const sim::TrueMap& truth) {
  const Eigen::Vector2d from = V(c.from), to = V(c.to);
  const double length = (to - from).norm();
  ClaimResult r;
  for (double s = 0.0; s <= length; s += 0.05) {
    const Eigen::Vector2d p = from + (to - from) * (s / length);
    if (truth.TrueClassAt(p.x(), p.y()) == sim::TrueClass::kObstacle) {
      r.holds = true;
      r.detail = fmt::format("blocked at ({:.2f}, {:.2f}), {:.1f} m along {:.1f} m", p.x(), p.y(), s, length);
      return r;
    }
  }
  r.detail = fmt::format("all {:.1f} m of the line is traversable", length);
  return r;
}

ClaimResult Verify(const TrueClassAt& c, const sim::World& w, const sim::TrueMap& truth) {
  const sim::TrueClass cls = truth.TrueClassAt(c.at[0], c.at[1]);
  const auto id = truth.MaterialIdAt(c.at[0], c.at[1]);
  const std::string material = id ? w.materials.at(*id).name : "(outside)";
  ClaimResult r;
  r.detail = fmt::format("at ({:g}, {:g}): {} {}", c.at[0], c.at[1],
                         cls == sim::TrueClass::kObstacle ? "OBSTACLE" : cls == sim::TrueClass::kGround ? "GROUND" : "none",
                         material);
  r.holds = cls == (c.obstacle ? sim::TrueClass::kObstacle : sim::TrueClass::kGround) && material == c.material;
  return r;
}

}  // namespace

sim::Polygon ToSim(const Polygon& polygon) {
  sim::Polygon out;
  for (const Point& p : polygon) out.vertices_m.push_back(V(p));
  return out;
}

ClaimResult VerifyClaim(const FeatureCheck& check, const sim::World& world, const sim::TrueMap& truth) {
  return std::visit([&](const auto& c) { return Verify(c, world, truth); }, check);
}

}  // namespace lagr::generate
