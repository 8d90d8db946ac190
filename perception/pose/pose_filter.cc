#include "perception/pose/pose_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vehicle/interface/vehicle_file.h"

namespace lagr::perception {
namespace {

constexpr int kX = 0, kY = 1, kYaw = 2, kV = 3, kW = 4;

double WrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Pitch from which the yaw-rate measurement adds sin(pitch) x roll rate (AddImu).
constexpr double kYawRatePitchRad = 10.0 * std::numbers::pi / 180.0;

}  // namespace

const Settings<PoseFilterOptions>& PoseFilterOptions::Declaration() {
  static const Settings<PoseFilterOptions> s = [] {
    Settings<PoseFilterOptions> s("pose_filter", "the pose filter: an EKF over (east, north, yaw, speed, yaw rate)");
    s.Field("accel_sigma_mps2", &PoseFilterOptions::accel_sigma_mps2, Range::LeftOpen(0, 100), "m/s²",
            "process noise: random forward acceleration");
    s.Field("yaw_accel_sigma_radps2", &PoseFilterOptions::yaw_accel_sigma_radps2, Range::LeftOpen(0, 100), "rad/s²",
            "process noise: random yaw acceleration");
    s.Field("position_sigma_mps", &PoseFilterOptions::position_sigma_mps, Range::LeftOpen(0, 10), "m/√s",
            "process noise: position random walk (skid, slip)");
    s.Field("yaw_sigma_radps", &PoseFilterOptions::yaw_sigma_radps, Range::LeftOpen(0, 10), "rad/√s",
            "process noise: heading random walk");
    s.Field("encoder_speed_sigma_mps", &PoseFilterOptions::encoder_speed_sigma_mps, Range::LeftOpen(0, 10), "m/s",
            "encoder speed measurement noise");
    s.Field("gyro_rate_sigma_radps", &PoseFilterOptions::gyro_rate_sigma_radps, Range::LeftOpen(0, 10), "rad/s",
            "gyro yaw-rate measurement noise (white + bias)");
    s.Field("gps_sigma_floor_m", &PoseFilterOptions::gps_sigma_floor_m, Range::LeftOpen(0, 100), "m",
            "lower bound of the GPS sigma used");
    s.Field("initial_position_sigma_m", &PoseFilterOptions::initial_position_sigma_m, Range::LeftOpen(0, 1000), "m",
            "initial position uncertainty");
    s.Field("initial_yaw_sigma_deg", &PoseFilterOptions::initial_yaw_sigma_deg, Range::LeftOpen(0, 180), "deg",
            "initial heading uncertainty");
    s.Field("gps_gate_sigma", &PoseFilterOptions::gps_gate_sigma, Range::LeftOpen(0, 1e6), "σ",
            "reject a GPS fix whose innovation is this many sigmas out (Mahalanobis)");
    s.Field("gps_relock_s", &PoseFilterOptions::gps_relock_s, Range::LeftOpen(0, 1e6), "s",
            "take a fix anyway after this long rejecting every one");
    s.Field("sensor_gap_s", &PoseFilterOptions::sensor_gap_s, Range::LeftOpen(0, 1e3), "s",
            "GPS or encoder readings further apart count as a gap (health figures only)");
    s.Field("track_check_m", &PoseFilterOptions::track_check_m, Range::LeftOpen(0, 1e3), "m",
            "GPS travel over which the heading is checked against the GPS track");
    s.Field("track_reset_deg", &PoseFilterOptions::track_reset_deg, Range::LeftOpen(0, 180), "deg",
            "a heading this far off the GPS track over `track_check_m` is reset to it");
    return s;
  }();
  return s;
}

void PoseFilterOptions::Validate() const { Declaration().Validate(*this); }

PoseFilterOptions PoseFilterOptions::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

PoseFilterOptions PoseFilterOptions::LoadFile(const std::string& path) {
  YamlMap root = VehicleFile().Load(path);
  return FromYaml(root);
}

PoseFilter::PoseFilter(const PoseFilterOptions& options) : options_(options) { options_.Validate(); }

void PoseFilter::Initialize(double t_s, const Eigen::Isometry3d& X_WV) {
  const Eigen::Matrix3d R = X_WV.linear();
  t_s_ = t_s;
  x_ << X_WV.translation().x(), X_WV.translation().y(), std::atan2(R(1, 0), R(0, 0)), 0.0, 0.0;
  z_m_ = X_WV.translation().z();
  pitch_rad_ = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  roll_rad_ = std::atan2(R(2, 1), R(2, 2));
  const double sp = options_.initial_position_sigma_m;
  const double sy = options_.initial_yaw_sigma_deg * std::numbers::pi / 180.0;
  P_.setZero();
  P_.diagonal() << sp * sp, sp * sp, sy * sy, 0.01, 0.01;
  last_encoders_.reset();
  health_ = PoseFilterHealth{};
  last_fix_used_t_s_ = t_s;
  rejecting_since_t_s_.reset();
  track_start_W_m_.reset();
  track_last_W_m_.reset();
  track_dead_reckoned_m_.setZero();
  track_last_dead_reckoned_m_.setZero();
  initialized_ = true;
}

void PoseFilter::PredictTo(double t_s) {
  if (!initialized_) throw std::logic_error("PoseFilter used before Initialize()");
  const double dt = t_s - t_s_;
  if (dt <= 0.0) return;  // same stamp (several sensors on one step) or stale
  const double yaw = x_[kYaw], v = x_[kV], w = x_[kW];
  const double c = std::cos(yaw), s = std::sin(yaw);
  // Height and the vertical component follow from the INS pitch and roll.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch_rad_, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll_rad_, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const double horizontal = std::hypot(R(0, 0), R(1, 0));
  const Eigen::Vector2d step_W_m(v * horizontal * c * dt, v * horizontal * s * dt);
  x_[kX] += step_W_m.x();
  x_[kY] += step_W_m.y();
  track_dead_reckoned_m_ += step_W_m;
  z_m_ += v * R(2, 0) * dt;
  x_[kYaw] = WrapAngle(yaw + w * dt);
  Covariance F = Covariance::Identity();
  F(kX, kYaw) = -v * horizontal * s * dt;
  F(kX, kV) = horizontal * c * dt;
  F(kY, kYaw) = v * horizontal * c * dt;
  F(kY, kV) = horizontal * s * dt;
  F(kYaw, kW) = dt;
  Covariance Q = Covariance::Zero();
  const double qp = options_.position_sigma_mps * options_.position_sigma_mps * dt;
  Q(kX, kX) = qp;
  Q(kY, kY) = qp;
  Q(kYaw, kYaw) = options_.yaw_sigma_radps * options_.yaw_sigma_radps * dt;
  Q(kV, kV) = options_.accel_sigma_mps2 * options_.accel_sigma_mps2 * dt;
  Q(kW, kW) = options_.yaw_accel_sigma_radps2 * options_.yaw_accel_sigma_radps2 * dt;
  P_ = F * P_ * F.transpose() + Q;
  t_s_ = t_s;
}

template <int M>
void PoseFilter::Update(const Eigen::Matrix<double, M, 1>& innovation, const Eigen::Matrix<double, M, 5>& H,
                        const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::Matrix<double, 5, M> K = P_ * H.transpose() * S.inverse();
  x_ += K * innovation;
  x_[kYaw] = WrapAngle(x_[kYaw]);
  // Joseph form: stays symmetric positive definite in long runs.
  const Covariance I_KH = Covariance::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
}

void PoseFilter::AddGps(const GpsFix& fix) {
  PredictTo(fix.t_s);
  if (!fix.valid) {
    ++health_.gps_fixes_invalid;
    return;
  }
  // A heading found far off the track: the position dead-reckoned with it is
  // suspect too, so its covariance is widened to this fix's innovation (as on
  // a relock) and the fix is taken.
  const bool heading_reset = CheckTrack(fix);
  const double sigma = std::max(fix.sigma_m, options_.gps_sigma_floor_m);
  Eigen::Matrix<double, 2, 5> H = Eigen::Matrix<double, 2, 5>::Zero();
  H(0, kX) = 1.0;
  H(1, kY) = 1.0;
  const Eigen::Vector2d innovation(fix.east_m - x_[kX], fix.north_m - x_[kY]);
  if (heading_reset) {
    P_(kX, kX) += innovation.x() * innovation.x();
    P_(kY, kY) += innovation.y() * innovation.y();
    rejecting_since_t_s_.reset();
  }
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * sigma * sigma;
  const Eigen::Matrix2d S = H * P_ * H.transpose() + R;
  const double mahalanobis = std::sqrt(innovation.dot(S.ldlt().solve(innovation)));
  health_.max_gps_mahalanobis = std::max(health_.max_gps_mahalanobis, mahalanobis);
  if (mahalanobis > options_.gps_gate_sigma) {
    if (!rejecting_since_t_s_) rejecting_since_t_s_ = fix.t_s;
    if (fix.t_s - *rejecting_since_t_s_ < options_.gps_relock_s) {
      ++health_.gps_fixes_rejected;
      return;
    }
    // Relock: the fixes have disagreed with the estimate for gps_relock_s; the
    // estimate is what drifted. Widen its position covariance to the innovation.
    ++health_.gps_relocks;
    P_(kX, kX) += innovation.x() * innovation.x();
    P_(kY, kY) += innovation.y() * innovation.y();
  }
  rejecting_since_t_s_.reset();
  ++health_.gps_fixes_used;
  const double gap_s = fix.t_s - last_fix_used_t_s_;
  if (gap_s > options_.sensor_gap_s) {
    health_.coasting_s += gap_s;
    health_.longest_coast_s = std::max(health_.longest_coast_s, gap_s);
  }
  last_fix_used_t_s_ = fix.t_s;
  Update<2>(innovation, H, R);
}

bool PoseFilter::CheckTrack(const GpsFix& fix) {
  const Eigen::Vector2d here(fix.east_m, fix.north_m);
  const double sigma_m = std::max(fix.sigma_m, options_.gps_sigma_floor_m);
  const auto restart = [&] {
    track_start_W_m_ = track_last_W_m_ = here;
    track_dead_reckoned_m_.setZero();
    track_last_dead_reckoned_m_.setZero();
  };
  if (!track_start_W_m_) {
    restart();
    return false;
  }
  // A jump between consecutive fixes (multipath, a fault) is no track: a step
  // longer than the dead-reckoned one by four sigmas of two fixes starts anew.
  const double step_m = (here - *track_last_W_m_).norm();
  const double step_dr_m = (track_dead_reckoned_m_ - track_last_dead_reckoned_m_).norm();
  if (step_m > step_dr_m + 4.0 * std::sqrt(2.0) * sigma_m) {
    restart();
    return false;
  }
  track_last_W_m_ = here;
  track_last_dead_reckoned_m_ = track_dead_reckoned_m_;
  const Eigen::Vector2d gps = here - *track_start_W_m_;
  const double gps_m = gps.norm();
  if (gps_m < options_.track_check_m) return false;
  const Eigen::Vector2d dr = track_dead_reckoned_m_;
  const double dr_m = dr.norm();
  restart();
  // Only where the wheels and GPS agree how far it went: a vehicle sliding
  // back with its wheels spinning forward has no heading to learn here.
  if (dr_m < 0.5 * gps_m || dr_m > 2.0 * gps_m) return false;
  const double off_rad = std::atan2(dr.x() * gps.y() - dr.y() * gps.x(), dr.dot(gps));
  if (std::abs(off_rad) * 180.0 / std::numbers::pi <= options_.track_reset_deg) return false;
  ++health_.heading_resets;
  x_[kYaw] = WrapAngle(x_[kYaw] + off_rad);
  // Its error now is that of the track over the span (two fixes' noise across
  // gps_m: a few degrees), and none of the old heading's correlations hold.
  for (int i = 0; i < 5; ++i) P_(kYaw, i) = P_(i, kYaw) = 0.0;
  P_(kYaw, kYaw) = 2.0 * sigma_m * sigma_m / (gps_m * gps_m);
  return true;
}

void PoseFilter::AddImu(const ImuSample& imu) {
  PredictTo(imu.t_s);
  roll_rad_ = imu.roll_rad;
  pitch_rad_ = imu.pitch_rad;
  // The heading's rate: the gyro vector rotated to the world vertical by the
  // INS's roll and pitch, plus what that misses of the Z-Y-X yaw's rate,
  // sin(pitch) x roll rate (rolling while pitched turns the heading: on a
  // grade, in a fall). Left out below kYawRatePitchRad of pitch, where it is
  // under a sixth of the roll rate and the rolling terrain of the flat courses
  // keeps the pitch (so their runs are as they were), and near a vertical
  // pitch, where the yaw angle has no meaning.
  const Eigen::Matrix3d R_tilt = (Eigen::AngleAxisd(imu.pitch_rad, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(imu.roll_rad, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  double yaw_rate = (R_tilt * imu.gyro_radps).z();
  const double cos_pitch = std::cos(imu.pitch_rad);
  if (std::abs(imu.pitch_rad) >= kYawRatePitchRad && std::abs(cos_pitch) > 0.1) {
    const Eigen::Vector3d& w = imu.gyro_radps;
    const double roll_rate =
        w.x() + (std::sin(imu.roll_rad) * w.y() + std::cos(imu.roll_rad) * w.z()) * std::tan(imu.pitch_rad);
    yaw_rate += std::sin(imu.pitch_rad) * roll_rate;
  }
  Eigen::Matrix<double, 1, 5> H = Eigen::Matrix<double, 1, 5>::Zero();
  H(0, kW) = 1.0;
  const double s = options_.gyro_rate_sigma_radps;
  Update<1>(Eigen::Matrix<double, 1, 1>(yaw_rate - x_[kW]), H, Eigen::Matrix<double, 1, 1>(s * s));
}

void PoseFilter::AddEncoders(const WheelEncoders& enc) {
  PredictTo(enc.t_s);
  if (last_encoders_ && enc.t_s > last_encoders_->t_s && enc.ticks_per_rev > 0) {
    const double dt = enc.t_s - last_encoders_->t_s;
    if (dt > options_.sensor_gap_s) {
      ++health_.encoder_gaps;
      health_.encoder_gap_s += dt;
    }
    const double ticks = 0.5 * static_cast<double>((enc.left_ticks - last_encoders_->left_ticks) +
                                                   (enc.right_ticks - last_encoders_->right_ticks));
    const double speed = ticks * 2.0 * std::numbers::pi * enc.wheel_radius_m / enc.ticks_per_rev / dt;
    Eigen::Matrix<double, 1, 5> H = Eigen::Matrix<double, 1, 5>::Zero();
    H(0, kV) = 1.0;
    const double s = options_.encoder_speed_sigma_mps;
    Update<1>(Eigen::Matrix<double, 1, 1>(speed - x_[kV]), H, Eigen::Matrix<double, 1, 1>(s * s));
  }
  last_encoders_ = enc;
}

PoseFilterHealth PoseFilter::health() const {
  PoseFilterHealth h = health_;
  const double gap_s = t_s_ - last_fix_used_t_s_;
  if (gap_s > options_.sensor_gap_s) {
    h.coasting_s += gap_s;
    h.longest_coast_s = std::max(h.longest_coast_s, gap_s);
  }
  return h;
}

PoseEstimate PoseFilter::Estimate() const {
  PoseEstimate e;
  e.t_s = t_s_;
  e.X_WV.linear() = (Eigen::AngleAxisd(x_[kYaw], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch_rad_, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll_rad_, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  e.X_WV.translation() = Eigen::Vector3d(x_[kX], x_[kY], z_m_);
  e.yaw_rad = x_[kYaw];
  e.speed_mps = x_[kV];
  e.yaw_rate_radps = x_[kW];
  e.covariance_xy_yaw = P_.topLeftCorner<3, 3>();
  return e;
}

}  // namespace lagr::perception
