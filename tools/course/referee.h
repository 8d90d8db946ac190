// Referee: judges a run from the ground truth, as LAGR's evaluators did from
// theirs. It watches the true pose every physics step and the robot's own
// reports (bumper, reflex events), keeps the run's metrics (path length, time
// in truly untraversable cells, bumper hits, stalls, the driven path, the
// largest true roll and pitch and whether the vehicle tipped) and says
// when the vehicle is at the goal: within the course's goal tolerance of it, by
// its true position. Nothing it knows reaches the robot.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planner/driving/navigator.h"
#include "sim/truth/ground_truth.h"
#include "tools/course/course_results.h"
#include "vehicle/interface/course_task.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::tools {

class Referee {
 public:
  // Tipped: the true tilt (the body's up axis from the vertical) reached this.
  // Well past the default body's static tipping angle (41 deg, atan(track / 2
  // / cg height)): a vehicle this far over is falling onto its side or roof.
  static constexpr double kTippedTiltDeg = 60.0;

  // `truth` must outlive the referee. The driven path keeps a true position
  // every path_sample_period_s of simulation time (for reports).
  Referee(const sim::TrueMap& truth, const CourseTask& task, double step_s, double path_sample_period_s = 0.1);

  void StartRun(int run, double t0_s, const Eigen::Isometry3d& X_WV_true);
  void OnBumper(const BumperState& bumper);
  void OnNavigator(const planner::NavigatorOutput& out);
  // After each physics step: true when the true position is at the goal (the run is won).
  bool OnStep(double t_s, const Eigen::Isometry3d& X_WV_true);
  // The run ends at t_s (goal, time limit, or the robot stopped); returns its result.
  RunResult EndRun(double t_s);

  const RunResult& run() const { return rr_; }
  double to_goal_m() const { return to_goal_m_; }

 private:
  const sim::TrueMap& truth_;
  const CourseTask task_;
  const double step_s_;
  const int path_sample_steps_;
  RunResult rr_;
  double t0_s_ = 0.0;
  int64_t step_ = 0;
  bool bumper_was_pressed_ = false;
  Eigen::Vector2d last_xy_ = Eigen::Vector2d::Zero();
  double to_goal_m_ = 0.0;
};

}  // namespace lagr::tools
