#include "perception/obstacles/obstacle_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lagr::perception {

int ObstacleLabels::Count(PointLabel l) const {
  return static_cast<int>(std::count(label.begin(), label.end(), l));
}

void ObstacleDetector::Detect(const RangeImage& range, ObstacleLabels* out) {
  const std::size_t n = static_cast<std::size_t>(range.width) * range.height;
  if (range.points_V.size() != n || range.state.size() != n)
    throw std::invalid_argument("ObstacleDetector::Detect: RangeImage buffers do not match width x height");
  out->width = range.width;
  out->height = range.height;
  out->label.assign(n, PointLabel::kNone);
  out->relief.assign(n, 0);
  steep_.assign(n, kUnlabelled);
  const float d = static_cast<float>(options_.max_step_m);
  const float slope = static_cast<float>(options_.max_ground_slope);
  // Every column at once, row by row from the bottom: the same column scans,
  // in memory order. refs[u] is column u's ground reference, seeded where the
  // front wheels touch the ground (from the estimated pose).
  refs_.assign(range.width, Eigen::Vector3f(static_cast<float>(front_wheel_contact_x_m_), 0.0f, 0.0f));
  const float slope2 = slope * slope;
  for (int v = range.height - 1; v >= 0; --v) {
    for (int u = 0; u < range.width; ++u) {
      const std::size_t i = range.index(u, v);
      if (range.state[i] != RangeState::kNear) continue;
      const Eigen::Vector3f& p = range.points_V[i];
      Eigen::Vector3f& ref = refs_[u];
      const float dz = p.z() - ref.z();
      // |dz| > slope * run, compared squared (no square root per pixel).
      const float dx = p.x() - ref.x(), dy = p.y() - ref.y();
      const bool abrupt = dz * dz > slope2 * (dx * dx + dy * dy);
      if (std::fabs(dz) > d && abrupt) {
        out->label[i] = PointLabel::kObstacle;
        steep_[i] = dz < 0.0f ? kFallingObstacle : kSteepObstacle;
        out->relief[i] = dz < 0.0f ? 1 : 0;
      } else {
        out->label[i] = PointLabel::kGround;
        if (!abrupt) ref = p, steep_[i] = kGentle;
        else steep_[i] = kSteepGround;
      }
    }
  }
  // The foot of an obstacle: steep GROUND pixels (within d of the reference,
  // but not reachable along a drivable slope) that lead, without gentle ground
  // between, up to OBSTACLE pixels belong to the same surface patch. Walking
  // each column top-down (the scan reversed), they become OBSTACLE. A step
  // lower than d never reaches an OBSTACLE pixel and stays GROUND. The foot
  // of a falling run (a drop's bank leading down to its bed) is relief too.
  in_obstacle_.assign(range.width, 0);
  for (int v = 0; v < range.height; ++v) {
    for (int u = 0; u < range.width; ++u) {
      const std::size_t i = range.index(u, v);
      switch (steep_[i]) {
        case kSteepObstacle:
        case kFallingObstacle: in_obstacle_[u] = steep_[i]; break;
        case kGentle: in_obstacle_[u] = 0; break;
        case kSteepGround:
          if (in_obstacle_[u]) {
            out->label[i] = PointLabel::kObstacle;
            out->relief[i] = in_obstacle_[u] == kFallingObstacle ? 1 : 0;
          }
          break;
        default: break;
      }
    }
  }
  // The markers turn GROUND to OBSTACLE only: what they turned is relief.
  before_markers_ = out->label;
  last_steep_pixels_ = steep_marker_.Mark(range, &out->label);
  last_drop_lips_ = options_.detect_drops ? drop_marker_.Mark(range, &out->label) : 0;
  if (last_steep_pixels_ > 0 || last_drop_lips_ > 0)
    for (std::size_t i = 0; i < n; ++i)
      if (before_markers_[i] != out->label[i]) out->relief[i] = 1;
}

}  // namespace lagr::perception
