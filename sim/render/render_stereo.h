// Rendering one stereo pair into the robot's StereoFrame: both eyes rendered
// with the same level of detail (chosen from the pair's midpoint), metered for
// auto exposure (sim/render/auto_exposure.h), then an exposure gain and seeded
// Gaussian pixel noise applied to each image, as a camera's sensor would.
// Optionally the left eye's rendered depth for `stereo: ideal`, and the left
// eye's truth for evaluation.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

#include "sim/world/heightfield.h"
#include "sim/render/renderer.h"
#include "sim/render/shadow_caster.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::sim {

struct CameraNoise {
  double pixel_sigma = 0.0;    // Gaussian noise per channel, 8-bit grey levels
  double exposure_gain = 1.0;  // multiplies every channel before noise
};

struct StereoRenderResult {
  StereoFrame frame;
  RenderedView left_truth;   // the left eye's clean render: rgb, depth, labels
  RenderedView right_truth;  // the right eye's
  // The pair's metered brightness at unit gain (MeterGrey of both clean
  // renders, averaged): what auto exposure reads.
  double metered_grey = 0.0;
};

// The two eyes of a pair on a vehicle at X_WV: the left camera at X_VC, the
// right one baseline_m along the left camera's x axis (rectified).
struct StereoEyePoses {
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  // Both eyes take their level of detail from here, so they see the same geometry.
  Eigen::Vector3d midpoint_W() const { return 0.5 * (X_WL.translation() + X_WR.translation()); }
};
StereoEyePoses EyePoses(const Eigen::Isometry3d& X_WV, const StereoPairModel& model);

// One eye of a stereo render: where it looks, what it reads back, its noise.
struct EyeRequest {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  PinholeIntrinsics K;
  Eigen::Vector3d lod_origin_W = Eigen::Vector3d::Zero();
  RenderOutputs outputs;
  uint64_t noise_seed = 0;
  std::optional<ShadowCaster> caster;  // the vehicle's shadow (Renderer::Draw)
};
struct EyeResult {
  RenderedView truth;  // the clean render (rgb empty unless `keep_clean_rgb`)
  ImageRgb8 image;     // what the camera delivers: gain and noise applied
  double metered_grey = 0.0;  // MeterGrey of the clean render
};

// The left and right eye requests of one pair. `with_truth` reads back depth
// and labels for both eyes; `with_ideal_depth` the left eye's depth. Both
// eyes get `caster` (the vehicle's box at X_WV: ChassisShadowCaster).
std::array<EyeRequest, 2> StereoEyeRequests(const Eigen::Isometry3d& X_WV, const StereoPairModel& model,
                                            uint64_t noise_seed, bool with_truth, bool with_ideal_depth,
                                            const std::optional<ShadowCaster>& caster = std::nullopt);
// Renders one eye, meters it and applies the camera noise to a copy (`keep_clean_rgb`) or
// in place, moving the colour into EyeResult::image.
EyeResult RenderEye(Renderer& renderer, const EyeRequest& request, const CameraNoise& noise, bool keep_clean_rgb);
// The second half of RenderEye, for a view drawn and read back already.
EyeResult ExposeEye(RenderedView clean, const EyeRequest& request, const CameraNoise& noise, bool keep_clean_rgb);
// The pair's frame from its two rendered eyes.
StereoRenderResult AssembleStereoFrame(const StereoPairModel& model, int pair_index, double t_s, EyeResult left,
                                       EyeResult right, bool with_ideal_depth);

// Renders pair `pair_index` of a vehicle at X_WV (true pose), truth included. `noise_seed`
// seeds the pixel noise; pass a different one per frame (e.g. MixSeed(world
// seed, frame number * 2 + pair)) so noise is independent over time yet the run
// is reproducible. With `with_ideal_depth` the frame carries the left eye's
// depth (StereoFrame::ideal_depth_m). `caster`: the vehicle's shadow caster
// (ChassisShadowCaster at X_WV), or none.
StereoRenderResult RenderStereoFrame(Renderer& renderer, const Eigen::Isometry3d& X_WV, const StereoPairModel& model,
                                     int pair_index, double t_s, const CameraNoise& noise, uint64_t noise_seed,
                                     bool with_ideal_depth, const std::optional<ShadowCaster>& caster = std::nullopt);

// The pose X_WV of a vehicle standing at (x, y) with heading yaw (from east,
// CCW): origin on the heightfield, z along the terrain normal there. For
// `lagr render` and tests; a running course takes the physics' true pose.
Eigen::Isometry3d StandingPose(const Heightfield& heightfield, double x_m, double y_m, double yaw_rad);

// Applies gain and noise in place (exposed for tests).
void ApplyCameraNoise(ImageRgb8& image, const CameraNoise& noise, uint64_t seed);

}  // namespace lagr::sim
