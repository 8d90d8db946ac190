#include "vehicle/model/camera_rig_config.h"

#include <cmath>

#include "vehicle/interface/vehicle_file.h"

namespace lagr::vehicle {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

}  // namespace

const Settings<StereoPairMount>& StereoPairMount::Declaration() {
  static const Settings<StereoPairMount> s = [] {
    Settings<StereoPairMount> s("cameras.pairs", "one stereo pair: where its left camera sits and where it looks");
    s.Field("name", &StereoPairMount::name, "used in `lagr render` file names");
    s.Field("position_m", &StereoPairMount::position_m, {Range::Any(), Range::Any(), Range::LeftOpen(0, 5)},
            "m, vehicle frame", "the pair's left camera: x forward, y left, z above the ground under the footprint centre");
    s.Field("yaw_deg", &StereoPairMount::yaw_deg, Range::Closed(-90, 90), "deg",
            "+ turns the view left (CCW seen from above)");
    s.Field("pitch_deg", &StereoPairMount::pitch_deg, Range::Closed(-30, 80), "deg",
            "+ tilts the view down; 22 deg puts ground from about 1 m to just above the horizon in view "
            "(vertical FOV 51 deg at 4:3)");
    s.Field("roll_deg", &StereoPairMount::roll_deg, Range::Closed(-30, 30), "deg", "rotation about the optical axis");
    return s;
  }();
  return s;
}

const Settings<CameraRigConfig>& CameraRigConfig::Declaration() {
  static const Settings<CameraRigConfig> s = [] {
    Settings<CameraRigConfig> s("cameras", "the stereo camera rig");
    s.Field("width_px", &CameraRigConfig::width_px, Range::Closed(16, 4096), "px",
            "image width of every camera (640x480 works)");
    s.Field("height_px", &CameraRigConfig::height_px, Range::Closed(16, 4096), "px", "image height of every camera");
    s.Field("rate_hz", &CameraRigConfig::rate_hz, Range::LeftOpen(0, 60), "Hz (simulation time)",
            "frame rate of each pair");
    s.Field("hfov_deg", &CameraRigConfig::hfov_deg, Range::Closed(10, 150), "deg",
            "horizontal field of view; fx = fy = (width/2)/tan(hfov/2), principal point at the image centre "
            "((w-1)/2, (h-1)/2)");
    s.Field("baseline_m", &CameraRigConfig::baseline_m, Range::LeftOpen(0, 1), "m",
            "the right camera sits this far along the left camera's +x (rectified pair)");
    s.Field("noise_sigma", &CameraRigConfig::noise_sigma, Range::Closed(0, 50), "8-bit grey levels",
            "Gaussian noise added to every channel of every pixel, seeded per frame");
    s.Field("exposure_gain", &CameraRigConfig::exposure_gain, Range::LeftOpen(0, 4), "factor",
            "multiplies every channel before the noise, then clamped to [0, 255]; with `exposure: auto` the "
            "gain each run starts from (within `auto_exposure`'s limits)");
    s.Choice("exposure", &CameraRigConfig::exposure, sim::ExposureModeChoices(),
             "`fixed`: `exposure_gain` on every frame; `auto`: each pair adapts its gain to its images "
             "(`auto_exposure`)");
    s.Section(&CameraRigConfig::auto_exposure);
    s.List(&CameraRigConfig::pairs, 1, 4,
           "the stereo pairs; the default, the robot's two: `pairs[0]` the LEFT pair (looks right, yaw -20), "
           "`pairs[1]` the RIGHT pair (looks left, yaw +20), at [0.3, ±0.1, 1.05]");
    return s;
  }();
  return s;
}

std::vector<StereoPairMount> CameraRigConfig::DefaultPairs() {
  StereoPairMount left;
  left.name = "left";
  left.position_m = Eigen::Vector3d(0.3, 0.1, 1.05);
  left.yaw_deg = -20.0;
  StereoPairMount right;
  right.name = "right";
  right.position_m = Eigen::Vector3d(0.3, -0.1, 1.05);
  right.yaw_deg = 20.0;
  return {left, right};
}

void CameraRigConfig::Validate() const { Declaration().Validate(*this); }

CameraRigConfig CameraRigConfig::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

CameraRigConfig CameraRigConfig::LoadFile(const std::string& path) {
  YamlMap root = VehicleFile().Load(path);
  return FromYaml(root);
}

PinholeIntrinsics CameraRigConfig::Intrinsics() const {
  PinholeIntrinsics K;
  K.width = width_px;
  K.height = height_px;
  K.fx_px = K.fy_px = 0.5 * width_px / std::tan(0.5 * hfov_deg * kDegToRad);
  K.cx_px = 0.5 * (width_px - 1);
  K.cy_px = 0.5 * (height_px - 1);
  return K;
}

Eigen::Isometry3d CameraRigConfig::X_VC(int pair_index) const {
  const StereoPairMount& p = pairs.at(static_cast<size_t>(pair_index));
  // Optical axes at zero angles: camera z = V x (forward), camera x = -V y (right), camera y = -V z (down).
  Eigen::Matrix3d R_VC0;
  R_VC0.col(0) = Eigen::Vector3d(0, -1, 0);
  R_VC0.col(1) = Eigen::Vector3d(0, 0, -1);
  R_VC0.col(2) = Eigen::Vector3d(1, 0, 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(p.yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(p.pitch_deg * kDegToRad, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_VC0 *
                            Eigen::AngleAxisd(p.roll_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p.position_m;
  return X;
}

StereoPairModel CameraRigConfig::PairModel(int pair_index) const {
  StereoPairModel m;
  m.intrinsics = Intrinsics();
  m.baseline_m = baseline_m;
  m.X_VC = X_VC(pair_index);
  return m;
}

}  // namespace lagr::vehicle
