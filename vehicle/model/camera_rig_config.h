// CameraRigConfig: the `cameras` section of vehicle/lagr.yaml, the LAGR robot's
// stereo pairs on the sensor mast (two on the robot; one to four here;
// docs/cameras.md lists every key).
//
// Each pair is a rectified pinhole pair; the right camera sits baseline_m along
// the left camera's +x. As on the robot, the LEFT pair is yawed to the RIGHT and
// the RIGHT pair to the LEFT, so their views cross and overlap ahead; both are
// pitched down so the ground from about 1 m to the horizon is in view. Images
// are rendered at rate_hz of simulation time, with Gaussian pixel noise and an
// exposure gain applied to both images of a pair: a fixed gain, or with
// `exposure: auto` one each pair adapts to what it sees (sim/render/auto_exposure.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/render/auto_exposure.h"
#include "tools/common/settings.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::vehicle {

struct StereoPairMount {
  std::string name;
  // The pair's left camera in the vehicle frame (x forward, y left, z up from
  // the ground under the footprint centre), metres.
  Eigen::Vector3d position_m = Eigen::Vector3d(0.3, 0.1, 1.05);
  double yaw_deg = 0.0;    // + turns the view to the left (CCW seen from above)
  double pitch_deg = 22.0; // + tilts the view down
  double roll_deg = 0.0;   // + rotates the image clockwise as seen by the camera

  static const Settings<StereoPairMount>& Declaration();
};

struct CameraRigConfig {
  int width_px = 320;
  int height_px = 240;
  double rate_hz = 5.0;
  double hfov_deg = 65.0;
  double baseline_m = 0.12;
  double noise_sigma = 2.0;    // Gaussian pixel noise, in 8-bit grey levels
  double exposure_gain = 1.0;  // multiplies every channel before noise and clamping
  // kAuto: each pair's gain follows its images (from exposure_gain at each run start).
  sim::ExposureMode exposure = sim::ExposureMode::kFixed;
  sim::AutoExposureOptions auto_exposure;
  // 1 to 4 pairs. The default, the robot's: pairs[0] the left pair (looks
  // right), pairs[1] the right pair (looks left).
  std::vector<StereoPairMount> pairs = DefaultPairs();

  static std::vector<StereoPairMount> DefaultPairs();

  // Throws ConfigError naming the key and value ("cameras.rate_hz: 0 is out of range: ...").
  void Validate() const;
  // Decodes the `cameras` section of a vehicle file's root mapping (absent = defaults), then validates.
  static CameraRigConfig FromYaml(YamlMap& root);
  static CameraRigConfig LoadFile(const std::string& path);
  static const Settings<CameraRigConfig>& Declaration();

  // The rectified pinhole intrinsics shared by all cameras.
  PinholeIntrinsics Intrinsics() const;
  // Pose of pair i's left camera (OpenCV optical frame) in the vehicle frame.
  Eigen::Isometry3d X_VC(int pair_index) const;
  StereoPairModel PairModel(int pair_index) const;
  double period_s() const { return 1.0 / rate_hz; }
};

}  // namespace lagr::vehicle
