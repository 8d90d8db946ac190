// The robot's interface: every sensor reading the onboard software receives.
//
// Plain, time-stamped value types with no Bullet or OpenGL in them, so that
// perception/ and planner/ can run from a log without the simulator. Ground truth
// is never in here (see sim/truth/ground_truth.h); nothing onboard can learn by peeking.
//
// Conventions, everywhere in lagr:
//   W  world frame: east-north-up metres, origin at the world file's lat/lon.
//   V  vehicle frame: x forward, y left, z up, origin on the ground between the
//      wheel axles' midpoint (the footprint centre).
//   C  camera frame: OpenCV optical convention, x right, y down, z forward.
//   X_AB is the pose of frame B in frame A (Drake's monogram notation).
//   Yaw is measured from east, counter-clockwise, in radians.
//   Time stamps t_s are simulation seconds, never the wall clock.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lagr {

// GPS fix, 5 to 10 Hz. Noise: white plus a slowly wandering bias.
struct GpsFix {
  double t_s = 0.0;
  bool valid = false;          // false during a dropout; the other fields are stale then
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double east_m = 0.0;         // the same fix in local W coordinates
  double north_m = 0.0;
  double sigma_m = 0.0;        // the receiver's reported horizontal 1-sigma
};

// Inertial measurement, vehicle frame V.
struct ImuSample {
  double t_s = 0.0;
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();   // specific force, includes gravity
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();   // angular rate
  // The INS's own integrated attitude (drifts with gyro bias).
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// Cumulative quantized wheel encoder ticks (one encoder per side).
struct WheelEncoders {
  double t_s = 0.0;
  int64_t left_ticks = 0;
  int64_t right_ticks = 0;
  int ticks_per_rev = 0;
  double wheel_radius_m = 0.0;
};

// The two forward infrared non-contact bumpers. A range equal to max_range_m
// means nothing was seen.
struct IrRanges {
  double t_s = 0.0;
  double left_range_m = 0.0;
  double right_range_m = 0.0;
  double max_range_m = 0.0;
};

// The physical front bumper (contact switch).
struct BumperState {
  double t_s = 0.0;
  bool pressed = false;
};

// Drive motors: current draw and a wheel-slip indicator.
struct MotorState {
  double t_s = 0.0;
  double left_current_a = 0.0;
  double right_current_a = 0.0;
  // 0 = wheels roll without slip, 1 = wheels spin with no motion. Derived on the
  // robot from encoders versus the INS, as a real robot would.
  double slip = 0.0;
};

// An 8-bit RGB image, rows top-down, 3 bytes a pixel, tightly packed.
struct ImageRgb8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> data;  // size width * height * 3
};

// A float image (metres of depth along the optical axis, or any scalar).
// Non-finite values mean "no value".
struct ImageF32 {
  int width = 0;
  int height = 0;
  std::vector<float> data;  // size width * height
};

// Pinhole intrinsics of a rectified camera.
struct PinholeIntrinsics {
  int width = 0;
  int height = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

// A rectified stereo pair's geometry: the left camera's pose on the vehicle,
// the right camera sits baseline_m along the left camera's +x.
struct StereoPairModel {
  PinholeIntrinsics intrinsics;
  double baseline_m = 0.0;
  Eigen::Isometry3d X_VC = Eigen::Isometry3d::Identity();  // left camera in vehicle frame
};

// One synchronized frame of one stereo pair.
struct StereoFrame {
  double t_s = 0.0;
  int pair_index = 0;  // 0 = left pair (looks right), 1 = right pair (looks left)
  StereoPairModel model;
  ImageRgb8 left;
  ImageRgb8 right;
  // Only with `stereo: ideal`: the range sensor is taken as perfect, left-camera
  // depth along the optical axis. Empty otherwise.
  ImageF32 ideal_depth_m;
};

}  // namespace lagr
