// RefinePath: a local improvement pass after a sampling planner, which only
// ever accepts a change that lowers the exact path cost J = integral of
// (1 + cost) ds (planner/planning/cost_map.h) and keeps every segment out of lethal
// cells, so it can never make a path worse or invalid.
//   1. Cost-aware shortcutting: from each vertex, jump to the farthest later
//      vertex (within a window) whose straight segment costs less than the
//      path between them.
//   2. Subdivision: segments longer than max_segment_m are split, giving the
//      path freedom to bend around graded costs.
//   3. Vertex relaxation, `rounds` times with a halving step (max_segment/2,
//      /4, ...): each interior vertex moves to the best of its 8 neighbours at
//      that step when that lowers the cost of its two segments.
//   4. A final shortcut pass removes vertices that no longer pay.
// Deterministic: a fixed visiting order, no randomness.
#pragma once

#include "planner/planning/cost_map.h"
#include "planner/planning/path.h"

namespace lagr::planner {

struct RefineOptions {
  int rounds = 6;
  double max_segment_m = 1.0;
  int shortcut_window = 48;  // vertices looked ahead by a shortcut
};

// `path` must be valid on `map` (every segment free); the result is valid and
// costs no more. A path with an invalid segment is returned unchanged.
Path RefinePath(const CostMap& map, const Path& path, const RefineOptions& options);

}  // namespace lagr::planner
