#include "tools/drive/trajectory_log.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"
#include "tools/common/euler_angles.h"

namespace lagr::tools {
namespace {

// Fixed precision, and never "-0.000000", so identical states print identically.
void Num(std::string& out, double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  out += ',';
  out += s;
}
void Empty(std::string& out, int n) { out.append(static_cast<size_t>(n), ','); }

}  // namespace

const std::string& TrajectoryLog::Header() {
  static const std::string h =
      "t_s,true_east_m,true_north_m,true_up_m,true_roll_rad,true_pitch_rad,true_yaw_rad,true_speed_mps,"
      "est_east_m,est_north_m,est_up_m,est_yaw_rad,est_speed_mps,est_yaw_rate_radps,"
      "cmd_left_mps,cmd_right_mps,"
      "gps_valid,gps_latitude_deg,gps_longitude_deg,gps_east_m,gps_north_m,gps_sigma_m,"
      "imu_accel_x_mps2,imu_accel_y_mps2,imu_accel_z_mps2,imu_gyro_x_radps,imu_gyro_y_radps,imu_gyro_z_radps,"
      "imu_roll_rad,imu_pitch_rad,imu_yaw_rad,"
      "enc_left_ticks,enc_right_ticks,ir_left_range_m,ir_right_range_m,bumper_pressed,"
      "motor_left_current_a,motor_right_current_a,motor_slip\n";
  return h;
}

TrajectoryLog::TrajectoryLog() { text_ = Header(); }

void TrajectoryLog::Append(const vehicle::RobotStepResult& step, const Eigen::Isometry3d& X, double true_speed_mps,
                           const PoseEstimate& est, const WheelCommand& cmd) {
  std::string& o = text_;
  o += fmt::format("{:.6f}", step.t_s);
  const EulerAnglesZyx attitude = EulerAnglesZyxOf(X.linear());
  Num(o, X.translation().x(), 4);
  Num(o, X.translation().y(), 4);
  Num(o, X.translation().z(), 4);
  Num(o, attitude.roll_rad, 5);
  Num(o, attitude.pitch_rad, 5);
  Num(o, attitude.yaw_rad, 5);
  Num(o, true_speed_mps, 4);
  Num(o, est.X_WV.translation().x(), 4);
  Num(o, est.X_WV.translation().y(), 4);
  Num(o, est.X_WV.translation().z(), 4);
  Num(o, est.yaw_rad, 5);
  Num(o, est.speed_mps, 4);
  Num(o, est.yaw_rate_radps, 5);
  Num(o, cmd.left_mps, 4);
  Num(o, cmd.right_mps, 4);
  if (step.gps) {
    o += step.gps->valid ? ",1" : ",0";
    Num(o, step.gps->latitude_deg, 9);
    Num(o, step.gps->longitude_deg, 9);
    Num(o, step.gps->east_m, 4);
    Num(o, step.gps->north_m, 4);
    Num(o, step.gps->sigma_m, 3);
  } else {
    Empty(o, 6);
  }
  if (step.imu) {
    for (int i = 0; i < 3; ++i) Num(o, step.imu->accel_mps2[i], 5);
    for (int i = 0; i < 3; ++i) Num(o, step.imu->gyro_radps[i], 6);
    Num(o, step.imu->roll_rad, 5);
    Num(o, step.imu->pitch_rad, 5);
    Num(o, step.imu->yaw_rad, 5);
  } else {
    Empty(o, 9);
  }
  if (step.encoders) {
    o += fmt::format(",{},{}", step.encoders->left_ticks, step.encoders->right_ticks);
  } else {
    Empty(o, 2);
  }
  if (step.ir) {
    Num(o, step.ir->left_range_m, 4);
    Num(o, step.ir->right_range_m, 4);
  } else {
    Empty(o, 2);
  }
  if (step.bumper) {
    o += step.bumper->pressed ? ",1" : ",0";
  } else {
    Empty(o, 1);
  }
  if (step.motors) {
    Num(o, step.motors->left_current_a, 3);
    Num(o, step.motors->right_current_a, 3);
    Num(o, step.motors->slip, 3);
  } else {
    Empty(o, 3);
  }
  o += '\n';
  ++rows_;
}

void TrajectoryLog::Write(const std::string& path) const { WriteFileAtomically(path, std::string_view(text_)); }

}  // namespace lagr::tools
