// RangeImage: stereo range for every pixel of a pair's left image, the input to
// obstacle detection (§3.1 opening) and to model building (§3.1 step 2).
// Produced by perception/stereo/stereo_range.h from a StereoFrame (real SGBM, or the
// ideal depth with `stereo: ideal`).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lagr::perception {

enum class RangeState : uint8_t {
  kNone = 0,  // no disparity (no range, no label)
  kNear = 1,  // valid, within the reliable range: gets a GROUND/OBSTACLE label
  kFar = 2,   // valid but beyond the reliable range: no label, still classified (§3.2)
};

struct RangeImage {
  double t_s = 0.0;
  int pair_index = 0;
  int width = 0;
  int height = 0;
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();  // the estimated pose used
  Eigen::Isometry3d X_VC = Eigen::Isometry3d::Identity();  // left camera on the vehicle
  // Per pixel, row-major, rows top-down. Points are NaN where state == kNone.
  std::vector<Eigen::Vector3f> points_V;  // vehicle frame
  std::vector<Eigen::Vector3f> points_W;  // world frame, via X_WV
  std::vector<RangeState> state;
  std::vector<float> range_m;             // distance from the camera, NaN where none

  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
};

}  // namespace lagr::perception
