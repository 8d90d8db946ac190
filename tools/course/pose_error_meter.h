// PoseErrorMeter: how far the robot's own pose estimate is from the truth, at
// each control tick of a run: the horizontal position error's maximum and RMS
// and the largest heading error. It judges from the truth, as the referee does,
// and nothing it knows reaches the robot.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "vehicle/interface/command_msgs.h"

namespace lagr::tools {

struct PoseError {
  double max_m = 0.0;
  double rms_m = 0.0;
  double max_yaw_deg = 0.0;
  int samples = 0;
};

class PoseErrorMeter {
 public:
  void StartRun() { *this = PoseErrorMeter{}; }
  void Add(const Eigen::Isometry3d& X_WV_true, const PoseEstimate& estimate) {
    const double e_m = (X_WV_true.translation().head<2>() - estimate.X_WV.translation().head<2>()).norm();
    const Eigen::Matrix3d& R = X_WV_true.linear();
    const double yaw_true = std::atan2(R(1, 0), R(0, 0));
    const double e_yaw = std::abs(std::remainder(estimate.yaw_rad - yaw_true, 2.0 * std::numbers::pi));
    error_.max_m = std::max(error_.max_m, e_m);
    error_.max_yaw_deg = std::max(error_.max_yaw_deg, e_yaw * 180.0 / std::numbers::pi);
    sum_sq_m2_ += e_m * e_m;
    ++error_.samples;
  }
  PoseError Result() const {
    PoseError e = error_;
    if (e.samples > 0) e.rms_m = std::sqrt(sum_sq_m2_ / e.samples);
    return e;
  }

 private:
  PoseError error_;
  double sum_sq_m2_ = 0.0;
};

}  // namespace lagr::tools
