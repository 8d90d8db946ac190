// FeatureCheck: what a generated world claims about itself, as data that a
// caller with the ground truth can verify (the generator links no simulator):
// which way is faster, where a dead end is, what the straight line runs into,
// what is hidden from where and which class a place truly has. The
// generators' tests check every claim on the true map of the loaded world.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "tools/generate/world_spec.h"

namespace lagr::generate {

// The shortest true way with `slow_way` closed (by the fast way) is shorter,
// by at least `min_ratio`, than the shortest with `fast_way` closed (by the
// slow way, if there is one at all); and it is the shortest way overall.
struct FasterWay {
  std::string what;
  std::vector<Polygon> fast_way;  // polygons that, closed, leave only the slow way
  std::vector<Polygon> slow_way;  // polygons that, closed, leave only the fast way
  double min_ratio = 1.0;
};

// `branch` is a dead end: `end` inside it is reachable from the start, the
// shortest way to the goal does not use it (closing it changes nothing), and
// with `mouth` closed `end` cannot reach the goal.
struct DeadEnd {
  std::string what;
  Polygon branch;
  Polygon mouth;
  Point end{};
};

// Going straight from `from` toward the goal enters `area`, crossing only
// traversable ground on the way there (from the start: the straight line
// leads there; from a stage's beginning in a course of several).
struct StraightLineInto {
  std::string what;
  Point from{};
  Polygon area;
};

// The segment from -> to crosses something not traversable: `to` cannot be
// seen from `from` at ground level.
struct SightBlocked {
  std::string what;
  Point from{}, to{};
};

// The true class at `at`, and its top material.
struct TrueClassAt {
  std::string what;
  Point at{};
  bool obstacle = false;
  std::string material;
};

using FeatureCheck = std::variant<FasterWay, DeadEnd, StraightLineInto, SightBlocked, TrueClassAt>;

}  // namespace lagr::generate
