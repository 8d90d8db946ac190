// Shared fixtures for the perception tests: synthetic cells, a ray-cast
// synthetic scene (flat ground, boxes, a step) with ideal range and a textured
// image, and hand-made range images that put exact point counts into cells.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"
#include "perception/learner/traversability_learner.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::perception::testing {

// A cell of `ground` + `obstacle` points whose four histograms all fall in
// bin `bin` (and bin + 1 for `spread` of them), contrast `contrast`.
AppearanceHistograms SyntheticCell(int bin, uint32_t ground, uint32_t obstacle, float contrast = 0.1f,
                                   double spread = 0.0);

struct SceneBox {
  Eigen::Vector3d min_V, max_V;   // axis-aligned, vehicle frame
  Eigen::Vector3i rgb{150, 60, 40};
};

struct Scene {
  Eigen::Vector3i ground_rgb{70, 120, 50};
  std::vector<SceneBox> boxes;
  double step_x_m = 1e9;  // the ground is raised by step_height_m beyond this x
  double step_height_m = 0.0;
  double near_range_m = 8.0;
  double far_range_m = 40.0;
  int noise = 25;          // per-channel noise amplitude
  uint64_t seed = 1;
};

struct SyntheticFrame {
  PinholeIntrinsics intrinsics;
  ImageRgb8 image;
  RangeImage range;
  std::vector<int> what;  // per pixel: -1 sky, 0 ground, 1 + box index
};

// A 320 x 240 camera 1 m up, pitched down by pitch_deg, looking along +x_V.
PinholeIntrinsics TestIntrinsics(int width = 320, int height = 240);
Eigen::Isometry3d TestCameraPose_VC(double pitch_deg = 20.0, double height_m = 1.0);

SyntheticFrame RenderScene(const Scene& scene, const Eigen::Isometry3d& X_WV = Eigen::Isometry3d::Identity(),
                           const PinholeIntrinsics& K = TestIntrinsics(),
                           const Eigen::Isometry3d& X_VC = TestCameraPose_VC());

// A width x height image of near-range points that all fall at p_W; the first
// `obstacle` pixels (in column-scan order, bottom-up) are OBSTACLE geometry,
// the next `ground` GROUND; the rest have no range. The image is textured
// with base colour `rgb` (seeded noise).
SyntheticFrame CellFrame(const Eigen::Vector2d& p_W, int ground, int obstacle, Eigen::Vector3i rgb = {70, 120, 50},
                         uint64_t seed = 1, int width = 40, int height = 40);

VehicleState StateAt(double t_s, const Eigen::Vector2d& xy = Eigen::Vector2d::Zero(), double yaw_rad = 0.0);

// Runs one frame of one view.
TraversabilityEvidence Step(TraversabilityLearner& learner, const SyntheticFrame& frame, const VehicleState& state);

}  // namespace lagr::perception::testing
