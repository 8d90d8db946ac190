// PoseFilter: the robot's own pose estimate, fusing GPS, INS and wheel
// encoders with an extended Kalman filter over the planar state
// (east, north, yaw, forward speed v, yaw rate w). It uses only the robot's
// interface types (vehicle/interface) and nothing from sim/: it never sees
// ground truth, and runs as well from a log.
//
//  - predict: a unicycle with constant v and w between measurements,
//    x += v cos(yaw) dt, y += v sin(yaw) dt, yaw += w dt, with white random
//    acceleration and yaw acceleration as process noise (plus a little position
//    and yaw noise for skid and slip the model does not capture);
//  - GPS: east/north, variance from the fix's reported sigma (floored);
//    invalid fixes (dropouts) are skipped, and the filter coasts on INS and
//    encoders. A fix whose innovation lies more than gps_gate_sigma standard
//    deviations out (Mahalanobis distance in the innovation covariance S) is
//    rejected as a jump (multipath). After gps_relock_s of nothing but rejected
//    fixes the filter takes the next one anyway, its position covariance
//    widened to the innovation, so that a filter that drifted away does not
//    reject the truth for ever;
//  - INS gyro: the heading's rate, a direct measurement of w: the gyro
//    rotated to the world vertical by the INS roll and pitch, plus, from 10 deg
//    of pitch, sin(pitch) x the roll rate (what the world-vertical rate misses
//    of the Z-Y-X yaw's rate while the vehicle rolls pitched: in a fall);
//  - encoders: forward speed from the tick increments, a measurement of v.
// Heading is observable through GPS over motion (the speed couples yaw to
// position); the INS's own integrated yaw drifts with gyro bias and is not used.
// The EKF's linearization cannot undo a heading that is far off (a fall or a
// slide that turned the vehicle; near 180 deg the position innovation has no
// component a yaw change explains), so beside it a track check compares, over
// every track_check_m of GPS travel, the displacement of the valid fixes with
// the filter's own dead-reckoned displacement over the same span: when they
// agree in length (the wheels did not slip it away) but point more than
// track_reset_deg apart, the heading is turned by that angle and its variance
// widened, and so is the position's (what was dead-reckoned with the wrong
// heading is off too). A step between consecutive fixes longer than the
// dead-reckoned one by four sigmas (a jump) starts the span anew. Driving
// normally the two agree within a few degrees and the check never fires; it
// changes nothing else.
// Roll and pitch of the 3-D pose come from the INS; height is dead-reckoned from
// speed and pitch (GPS here gives no altitude).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/sensor_msgs.h"
#include "tools/common/settings.h"

namespace lagr::perception {

struct PoseFilterOptions {
  double accel_sigma_mps2 = 0.5;          // process: random forward acceleration
  double yaw_accel_sigma_radps2 = 1.0;    // process: random yaw acceleration
  double position_sigma_mps = 0.05;       // process: position random walk, m / sqrt(s)
  double yaw_sigma_radps = 0.01;          // process: heading random walk, rad / sqrt(s)
  double encoder_speed_sigma_mps = 0.05;  // encoder speed measurement
  double gyro_rate_sigma_radps = 0.01;    // gyro yaw-rate measurement
  double gps_sigma_floor_m = 0.1;         // GPS variance is at least this squared
  double initial_position_sigma_m = 0.5;
  double initial_yaw_sigma_deg = 2.0;
  double gps_gate_sigma = 5.0;            // reject a fix this many sigmas (Mahalanobis) out
  double gps_relock_s = 10.0;             // accept again after this long rejecting every fix
  double sensor_gap_s = 0.5;              // readings further apart than this: a gap (health counts)
  double track_check_m = 5.0;             // GPS travel over which the heading is checked against the track
  double track_reset_deg = 45.0;          // a heading this far off the GPS track is reset to it

  void Validate() const;  // throws ConfigError naming the key and value
  // Decodes the `pose_filter` section of a vehicle file's root mapping.
  static PoseFilterOptions FromYaml(YamlMap& root);
  static PoseFilterOptions LoadFile(const std::string& path);
  static const Settings<PoseFilterOptions>& Declaration();
};

// What the filter noticed of its sensors since Initialize (reported in results.json).
struct PoseFilterHealth {
  int gps_fixes_used = 0;
  int gps_fixes_invalid = 0;     // the receiver reported no fix
  int gps_fixes_rejected = 0;    // failed the innovation gate
  int gps_relocks = 0;           // taken after gps_relock_s of rejections
  int heading_resets = 0;        // the track check turned the heading (track_reset_deg)
  double max_gps_mahalanobis = 0.0;  // largest innovation seen, in sigmas
  double coasting_s = 0.0;       // time in gaps longer than sensor_gap_s between used fixes
  double longest_coast_s = 0.0;
  int encoder_gaps = 0;          // gaps longer than sensor_gap_s between encoder readings
  double encoder_gap_s = 0.0;
};

class PoseFilter {
 public:
  explicit PoseFilter(const PoseFilterOptions& options = {});
  const PoseFilterOptions& options() const { return options_; }

  // Starts at a known pose (the course start) at rest.
  void Initialize(double t_s, const Eigen::Isometry3d& X_WV);
  bool initialized() const { return initialized_; }

  // Measurements, in time order; each first predicts to its time stamp.
  void AddGps(const GpsFix& fix);
  void AddImu(const ImuSample& imu);
  void AddEncoders(const WheelEncoders& encoders);

  // Up to the time of the last measurement (a coast still going counts).
  PoseFilterHealth health() const;

  // The estimate at the time of the last measurement.
  PoseEstimate Estimate() const;
  using State = Eigen::Matrix<double, 5, 1>;
  using Covariance = Eigen::Matrix<double, 5, 5>;
  const State& state() const { return x_; }
  const Covariance& covariance() const { return P_; }

 private:
  void PredictTo(double t_s);
  // The track check on a valid fix; true if it reset the heading.
  bool CheckTrack(const GpsFix& fix);
  template <int M>
  void Update(const Eigen::Matrix<double, M, 1>& innovation, const Eigen::Matrix<double, M, 5>& H,
              const Eigen::Matrix<double, M, M>& R);

  const PoseFilterOptions options_;
  bool initialized_ = false;
  double t_s_ = 0.0;
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  double z_m_ = 0.0;
  double roll_rad_ = 0.0;
  double pitch_rad_ = 0.0;
  std::optional<WheelEncoders> last_encoders_;
  PoseFilterHealth health_;
  double last_fix_used_t_s_ = 0.0;   // Initialize counts as a fix (the start pose is known)
  std::optional<double> rejecting_since_t_s_;
  // The track check's span: the valid fix it starts at, the latest one, and
  // the predicted (dead-reckoned) horizontal displacement since the start, now
  // and at the latest fix.
  std::optional<Eigen::Vector2d> track_start_W_m_;
  std::optional<Eigen::Vector2d> track_last_W_m_;
  Eigen::Vector2d track_dead_reckoned_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d track_last_dead_reckoned_m_ = Eigen::Vector2d::Zero();
};

}  // namespace lagr::perception
