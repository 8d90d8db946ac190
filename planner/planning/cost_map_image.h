// Cost maps and paths as PNG images, north up: free ground green, rising cost
// through yellow to red (red at max_cost per metre and above), unknown cells
// grey, lethal cells black; the planned path in magenta and the driven path in
// cyan on top. Written whole with WriteFileAtomically.
#pragma once

#include <string>

#include "planner/planning/cost_map.h"
#include "planner/planning/path.h"

namespace lagr::planner {

struct CostMapImageOptions {
  int pixels_per_cell = 2;
  double max_cost = 6.0;  // cost per metre shown as full red
};

// Either path may be null. Throws std::runtime_error naming the file on failure.
void WriteCostMapPng(const std::string& path, const CostMap& map, const Path* planned, const Path* driven,
                     const CostMapImageOptions& options = {});

}  // namespace lagr::planner
