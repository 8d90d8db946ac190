// StereoObstacleMapper: the geometry-only baseline's perception, like the LAGR
// Baseline system teams were scored against: stereo obstacle detection (§3.1
// opening, perception/obstacles/obstacle_detector.h) projected straight into the ground
// plane, with no appearance learning. Each frame, every near-range labelled
// pixel votes for the cell (cell_size_m, world-aligned) under its world point;
// a cell's evidence is numOBSTACLE / (numOBSTACLE + numGROUND) of its votes,
// sent as kStereoGeometry.
#pragma once

#include <span>
#include <vector>

#include "perception/obstacles/obstacle_detector.h"
#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"
#include "vehicle/interface/onboard_msgs.h"

namespace lagr::perception {

class StereoObstacleMapper {
 public:
  StereoObstacleMapper(const PerceptionOptions& options, const RobotDescription& robot);

  // Labels each range image and returns the frame's cell evidence, in a
  // deterministic (row-major cell) order. Cells with fewer than min_votes
  // labelled pixels are left out as too thin to judge.
  TraversabilityEvidence ProcessFrame(double t_s, std::span<const RangeImage* const> ranges);

  const std::vector<ObstacleLabels>& last_labels() const { return labels_; }

 private:
  const PerceptionOptions options_;
  ObstacleDetector detector_;
  std::vector<ObstacleLabels> labels_;
};

}  // namespace lagr::perception
