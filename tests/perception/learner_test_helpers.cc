#include "tests/perception/learner_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace lagr::perception::testing {

AppearanceHistograms SyntheticCell(int bin, uint32_t ground, uint32_t obstacle, float contrast, double spread) {
  AppearanceHistograms a;
  const uint32_t n = ground + obstacle;
  const uint32_t moved = static_cast<uint32_t>(std::lround(spread * n));
  for (int h = 0; h < kNumHistograms; ++h) {
    a.bins[h][bin] = n - moved;
    a.bins[h][std::min(bin + 1, kNumBins - 1)] += moved;
  }
  a.points = n;
  a.ground = ground;
  a.obstacle = obstacle;
  a.contrast_sum = static_cast<double>(contrast) * n;
  return a;
}

PinholeIntrinsics TestIntrinsics(int width, int height) {
  return {width, height, 250.0, 250.0, width / 2.0, height / 2.0};
}

Eigen::Isometry3d TestCameraPose_VC(double pitch_deg, double height_m) {
  const double th = pitch_deg * M_PI / 180.0;
  const Eigen::Vector3d f(std::cos(th), 0, -std::sin(th)), r(0, -1, 0), d(-std::sin(th), 0, -std::cos(th));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = r;
  X.linear().col(1) = d;
  X.linear().col(2) = f;
  X.translation() = Eigen::Vector3d(0, 0, height_m);
  return X;
}

namespace {

// Ray-box slab test; returns the entry distance or +inf.
double HitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const SceneBox& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(d[k]) < 1e-12) {
      if (o[k] < b.min_V[k] || o[k] > b.max_V[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (b.min_V[k] - o[k]) / d[k], c = (b.max_V[k] - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

uint8_t Clamp8(int v) { return static_cast<uint8_t>(std::clamp(v, 0, 255)); }

void Paint(ImageRgb8& img, std::size_t i, const Eigen::Vector3i& rgb, int noise, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> n(-noise, noise);
  const int lum = n(rng);
  for (int c = 0; c < 3; ++c) img.data[3 * i + c] = Clamp8(rgb[c] + lum + n(rng) / 3);
}

}  // namespace

SyntheticFrame RenderScene(const Scene& scene, const Eigen::Isometry3d& X_WV, const PinholeIntrinsics& K,
                           const Eigen::Isometry3d& X_VC) {
  SyntheticFrame f;
  f.intrinsics = K;
  const int w = K.width, h = K.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  f.image = {w, h, std::vector<uint8_t>(n * 3)};
  RangeImage& r = f.range;
  r.width = w;
  r.height = h;
  r.X_WV = X_WV;
  r.X_VC = X_VC;
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  r.points_V.assign(n, nan3);
  r.points_W.assign(n, nan3);
  r.state.assign(n, RangeState::kNone);
  r.range_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  f.what.assign(n, -1);
  std::mt19937_64 rng(scene.seed);
  const Eigen::Vector3d o = X_VC.translation();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = r.index(u, v);
      const Eigen::Vector3d d = X_VC.linear() * Eigen::Vector3d((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1);
      double t = std::numeric_limits<double>::infinity();
      int what = -1;
      if (d.z() < 0) {
        t = -o.z() / d.z();
        what = 0;
        const Eigen::Vector3d p = o + t * d;
        if (p.x() > scene.step_x_m) {  // the raised part of a step
          const double ts = (scene.step_height_m - o.z()) / d.z();
          const Eigen::Vector3d ps = o + ts * d;
          if (ps.x() >= scene.step_x_m) t = ts;
          else t = (scene.step_x_m - o.x()) / d.x();  // the step's face
        }
      }
      for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
        const double tb = HitBox(o, d, scene.boxes[b]);
        if (tb < t) t = tb, what = 1 + static_cast<int>(b);
      }
      f.what[i] = what;
      if (what < 0) {
        Paint(f.image, i, {120, 160, 230}, 3, rng);
        continue;
      }
      Paint(f.image, i, what == 0 ? scene.ground_rgb : scene.boxes[what - 1].rgb, scene.noise, rng);
      const Eigen::Vector3d p_V = o + t * d;
      const double range = (p_V - o).norm();
      if (range > scene.far_range_m) continue;
      r.points_V[i] = p_V.cast<float>();
      r.points_W[i] = (X_WV * p_V).cast<float>();
      r.range_m[i] = static_cast<float>(range);
      r.state[i] = range <= scene.near_range_m ? RangeState::kNear : RangeState::kFar;
    }
  return f;
}

SyntheticFrame CellFrame(const Eigen::Vector2d& p_W, int ground, int obstacle, Eigen::Vector3i rgb, uint64_t seed,
                         int width, int height) {
  SyntheticFrame f;
  f.intrinsics = TestIntrinsics(width, height);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  f.image = {width, height, std::vector<uint8_t>(n * 3)};
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < n; ++i) Paint(f.image, i, rgb, 25, rng);
  RangeImage& r = f.range;
  r.width = width;
  r.height = height;
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  r.points_V.assign(n, nan3);
  r.points_W.assign(n, nan3);
  r.state.assign(n, RangeState::kNone);
  r.range_m.assign(n, 5.0f);
  f.what.assign(n, 0);
  // Interior pixels only (the border has no LBP), column by column, bottom-up.
  int left_obstacle = obstacle, left_ground = ground;
  for (int u = 1; u + 1 < width; ++u)
    for (int v = height - 2; v >= 1; --v) {
      const std::size_t i = r.index(u, v);
      // All points sit at the wheel-contact x so the run is 0: any height
      // above d is abrupt, height 0 is ground.
      if (left_obstacle > 0) {
        --left_obstacle;
        r.points_V[i] = Eigen::Vector3f(0.4f, 0.0f, 1.0f);
      } else if (left_ground > 0) {
        --left_ground;
        r.points_V[i] = Eigen::Vector3f(0.4f, 0.0f, 0.0f);
      } else {
        continue;
      }
      r.points_W[i] = Eigen::Vector3f(static_cast<float>(p_W.x()), static_cast<float>(p_W.y()), 0.0f);
      r.state[i] = RangeState::kNear;
    }
  return f;
}

VehicleState StateAt(double t_s, const Eigen::Vector2d& xy, double yaw_rad) {
  VehicleState s;
  s.pose.t_s = t_s;
  s.pose.X_WV = Eigen::Translation3d(xy.x(), xy.y(), 0.0) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  s.pose.yaw_rad = yaw_rad;
  s.bumper.t_s = s.motor.t_s = t_s;
  return s;
}

TraversabilityEvidence Step(TraversabilityLearner& learner, const SyntheticFrame& frame, const VehicleState& state) {
  const CameraView view{&frame.image, &frame.range, frame.intrinsics};
  return learner.ProcessFrame(state, std::span<const CameraView>(&view, 1));
}

}  // namespace lagr::perception::testing
