// ScriptedDrive: plays a WheelCommandScript on a vehicle::SimulatedRobot with the pose
// filter in the loop, logging every step that has a reading (TrajectoryLog) and
// the summary figures `lagr drive` prints. The filter sees only the readings;
// the truth goes only to the log and the error statistics.
#pragma once

#include <cstdint>
#include <string>

#include "perception/pose/pose_filter.h"
#include "vehicle/model/simulated_robot.h"
#include "tools/drive/trajectory_log.h"
#include "tools/drive/wheel_command_script.h"

namespace lagr::tools {

struct ScriptedDriveResult {
  TrajectoryLog log;
  bool ok = true;                 // false if the physics diverged (the log stops there)
  std::string error;
  double sim_time_s = 0.0;
  int64_t steps = 0;
  double distance_m = 0.0;        // true horizontal path length
  Eigen::Isometry3d final_true_X_WV = Eigen::Isometry3d::Identity();
  PoseEstimate final_estimate;
  double final_position_error_m = 0.0;
  double max_position_error_m = 0.0;
  double rms_position_error_m = 0.0;  // over the logged rows
  int bumper_hits = 0;            // presses after >= 0.25 s released (debounced)
};

// Runs the whole script from the robot's current state (normally just built or
// Reset), initializing the filter at the robot's true start pose.
ScriptedDriveResult RunScriptedDrive(vehicle::SimulatedRobot& robot, const WheelCommandScript& script,
                                     const perception::PoseFilterOptions& filter_options);

}  // namespace lagr::tools
