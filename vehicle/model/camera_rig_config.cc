#include "vehicle/model/camera_rig_config.h"

#include <cmath>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::vehicle {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void Check(bool ok, const std::string& name, double value, const char* what) {
  if (!ok) throw ConfigError(fmt::format("{} ({}) {}", name, value, what));
}

}  // namespace

std::array<StereoPairMount, 2> CameraRigConfig::DefaultPairs() {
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

void CameraRigConfig::Validate() const {
  Check(width_px >= 16 && width_px <= 4096, "cameras.width_px", width_px, "must be in [16, 4096]");
  Check(height_px >= 16 && height_px <= 4096, "cameras.height_px", height_px, "must be in [16, 4096]");
  Check(rate_hz > 0 && rate_hz <= 60, "cameras.rate_hz", rate_hz, "must be in (0, 60]");
  Check(hfov_deg >= 10 && hfov_deg <= 150, "cameras.hfov_deg", hfov_deg, "must be in [10, 150]");
  Check(baseline_m > 0 && baseline_m <= 1, "cameras.baseline_m", baseline_m, "must be in (0, 1]");
  Check(noise_sigma >= 0 && noise_sigma <= 50, "cameras.noise_sigma", noise_sigma, "must be in [0, 50]");
  Check(exposure_gain > 0 && exposure_gain <= 4, "cameras.exposure_gain", exposure_gain, "must be in (0, 4]");
  for (int i = 0; i < 2; ++i) {
    const StereoPairMount& p = pairs[i];
    const std::string key = fmt::format("cameras.pairs[{}]", i);
    Check(p.position_m.z() > 0 && p.position_m.z() <= 5, key + ".position_m[2]", p.position_m.z(), "must be in (0, 5]");
    Check(std::abs(p.yaw_deg) <= 90, key + ".yaw_deg", p.yaw_deg, "must be in [-90, 90]");
    Check(p.pitch_deg >= -30 && p.pitch_deg <= 80, key + ".pitch_deg", p.pitch_deg, "must be in [-30, 80]");
    Check(std::abs(p.roll_deg) <= 30, key + ".roll_deg", p.roll_deg, "must be in [-30, 30]");
  }
}

CameraRigConfig CameraRigConfig::FromYaml(YamlMap& root) {
  CameraRigConfig c;
  if (auto m = root.GetMap("cameras")) {
    c.width_px = m->GetInt("width_px", c.width_px, Range::Closed(16, 4096));
    c.height_px = m->GetInt("height_px", c.height_px, Range::Closed(16, 4096));
    c.rate_hz = m->Get("rate_hz", c.rate_hz, Range::LeftOpen(0, 60));
    c.hfov_deg = m->Get("hfov_deg", c.hfov_deg, Range::Closed(10, 150));
    c.baseline_m = m->Get("baseline_m", c.baseline_m, Range::LeftOpen(0, 1));
    c.noise_sigma = m->Get("noise_sigma", c.noise_sigma, Range::Closed(0, 50));
    c.exposure_gain = m->Get("exposure_gain", c.exposure_gain, Range::LeftOpen(0, 4));
    if (m->Has("pairs")) {
      std::vector<YamlMap> pairs = m->GetMapList("pairs");
      if (pairs.size() != 2) m->Fail("pairs", fmt::format("expected exactly 2 pairs (left, right), got {}", pairs.size()));
      for (int i = 0; i < 2; ++i) {
        StereoPairMount& p = c.pairs[i];
        YamlMap& pm = pairs[i];
        p.name = pm.GetString("name", p.name);
        p.position_m = pm.GetVector3("position_m", p.position_m);
        if (!(p.position_m.z() > 0 && p.position_m.z() <= 5)) {
          pm.Fail("position_m", fmt::format("height {} is out of range (0, 5]", p.position_m.z()));
        }
        p.yaw_deg = pm.Get("yaw_deg", p.yaw_deg, Range::Closed(-90, 90));
        p.pitch_deg = pm.Get("pitch_deg", p.pitch_deg, Range::Closed(-30, 80));
        p.roll_deg = pm.Get("roll_deg", p.roll_deg, Range::Closed(-30, 30));
        pm.Finish();
      }
    } else {
      m->GetMapList("pairs");  // marks the key as read
    }
    m->Finish();
  }
  c.Validate();
  return c;
}

CameraRigConfig CameraRigConfig::LoadFile(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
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
