// ObstacleDetector: GROUND / OBSTACLE labels from stereo range (§3.1 opening,
// after Chang et al. 1999).
//
// Each image column is scanned bottom-up (near to far), carrying a ground
// reference point that starts where the front wheels touch the ground: in the
// vehicle frame V (origin on the ground, z up, from the estimated pose) the
// point (wheelbase / 2, 0, 0) of the robot's description. For each pixel with near range, with
// dz its height above (or below) the reference and run its horizontal distance
// from it:
//   OBSTACLE  if |dz| > d (max_step_m) and |dz| > max_ground_slope * run:
//             it rises or falls more than d, and abruptly enough;
//   GROUND    otherwise. The reference moves to the pixel only when it is
//             reachable along a drivable slope (|dz| <= max_ground_slope * run),
//             so the foot of a wall or the lip of a low step cannot drag the
//             reference up it, while gentle hills are followed.
// A second pass relabels the foot of each obstacle: steep GROUND pixels that
// lead, with no drivable ground between, up to OBSTACLE pixels are part of the
// same rising surface patch and become OBSTACLE (so a barrier's cells are not
// diluted by its lowest d metres); a low step stays GROUND.
// Pixels with no range (kNone) and far pixels (kFar) get no label.
// Then, beyond the paper, two markers turn GROUND to OBSTACLE where the test
// above cannot see a hazard: smooth faces steeper than max_climb_slope_deg
// (steep_ground_marker.h) and, with detect_drops (off by default), the lips
// of drops (drop_lip_marker.h).
// Each OBSTACLE pixel also records whether it is a relief obstacle
// (ObstacleLabels::relief): one the ground's own shape makes, not something
// standing on it. Those are the markers' pixels and the column test's points
// lying more than d below the ground reference (a drop's bed or far bank), with
// the foot of such a run; points rising above the reference are not, since
// grass, brush and solids rise too. A horizontal IR ranger above the ground
// cannot see a relief obstacle, so the world model keeps its clear rays off
// cells whose obstacle points are mostly relief (planner/world_model/world_model.h).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/perception_options.h"
#include "perception/obstacles/drop_lip_marker.h"
#include "perception/obstacles/steep_ground_marker.h"
#include "perception/stereo/range_image.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::perception {

struct ObstacleLabels {
  int width = 0;
  int height = 0;
  std::vector<PointLabel> label;  // row-major, rows top-down, like the RangeImage
  // Per pixel, 1 where the label is a relief OBSTACLE (see the file comment).
  std::vector<uint8_t> relief;

  PointLabel at(int u, int v) const { return label[static_cast<std::size_t>(v) * width + u]; }
  int Count(PointLabel l) const;
};

class ObstacleDetector {
 public:
  ObstacleDetector(const PerceptionOptions& options, const RobotDescription& robot)
      : options_(options),
        front_wheel_contact_x_m_(robot.drive.front_wheel_contact_x_m()),
        steep_marker_(options),
        drop_marker_(options) {}

  // Labels every pixel of `range`; reuses `out`'s buffer.
  void Detect(const RangeImage& range, ObstacleLabels* out);

  // What the markers did in the last Detect(): GROUND pixels of steep cells
  // made OBSTACLE, and lips of drops found.
  int last_steep_pixels() const { return last_steep_pixels_; }
  int last_drop_lips() const { return last_drop_lips_; }
  const SteepGroundMarker& steep_marker() const { return steep_marker_; }

 private:
  const PerceptionOptions options_;
  const double front_wheel_contact_x_m_;
  // Scratch, reused across frames.
  // kFallingObstacle: an OBSTACLE more than d below the reference.
  enum : uint8_t { kUnlabelled = 0, kGentle = 1, kSteepGround = 2, kSteepObstacle = 3, kFallingObstacle = 4 };
  std::vector<Eigen::Vector3f> refs_;  // per-column ground reference
  std::vector<uint8_t> steep_;         // per pixel, how it was labelled
  std::vector<uint8_t> in_obstacle_;   // per column, during the second pass: 0, or the obstacle's kind
  std::vector<PointLabel> before_markers_;  // the labels the markers were given
  SteepGroundMarker steep_marker_;
  DropLipMarker drop_marker_;
  int last_steep_pixels_ = 0;
  int last_drop_lips_ = 0;
};

}  // namespace lagr::perception
