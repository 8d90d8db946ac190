// TrajectoryLog: the CSV of a drive (DIR/trajectory.csv of `lagr drive`). One
// row per physics step on which any sensor reading became due: simulation time,
// the true pose, the pose filter's estimate, the command, and every reading of
// that step; cells of sensors with no reading on that row are empty. The header
// names every column with its unit (docs/vehicle.md lists them). Numbers are
// printed with fixed precision, so equal runs give byte-identical files.
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "vehicle/interface/command_msgs.h"
#include "vehicle/model/simulated_robot.h"

namespace lagr::tools {

class TrajectoryLog {
 public:
  TrajectoryLog();
  static const std::string& Header();

  void Append(const vehicle::RobotStepResult& step, const Eigen::Isometry3d& true_X_WV, double true_speed_mps,
              const PoseEstimate& estimate, const WheelCommand& command);
  int row_count() const { return rows_; }
  const std::string& text() const { return text_; }
  // Writes the whole file atomically.
  void Write(const std::string& path) const;

 private:
  std::string text_;
  int rows_ = 0;
};

}  // namespace lagr::tools
