#include "tests/planner/planner_test_helpers.h"

#include <cmath>

namespace lagr::planner::testing {

RawMap::RawMap(double size_x_m, double size_y_m, double res, float fill) {
  geometry.resolution_m = res;
  geometry.width = static_cast<int>(std::lround(size_x_m / res));
  geometry.height = static_cast<int>(std::lround(size_y_m / res));
  cost.assign(geometry.cell_count(), fill);
}

RawMap& RawMap::Box(double x0, double y0, double x1, double y1, float value) {
  for (int iy = 0; iy < geometry.height; ++iy)
    for (int ix = 0; ix < geometry.width; ++ix) {
      const Eigen::Vector2d c = geometry.CenterOf(ix, iy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) cost[geometry.Flat(ix, iy)] = value;
    }
  return *this;
}

CostMap RawMap::Build(const CostMapOptions& options) const { return CostMap::FromRawCosts(geometry, cost, options); }

CostMapOptions NoInflation() {
  CostMapOptions o;
  o.lethal_inflation_m = 0.0;
  o.cost_inflation_m = 0.0;
  o.inflation_cost = 0.0;
  return o;
}

void Unicycle::Step(const WheelCommand& c, double dt) {
  v = 0.5 * (c.left_mps + c.right_mps);
  w = (c.right_mps - c.left_mps) / track_m;
  x += v * std::cos(yaw + 0.5 * w * dt) * dt;
  y += v * std::sin(yaw + 0.5 * w * dt) * dt;
  yaw = std::remainder(yaw + w * dt, 2.0 * M_PI);
  t += dt;
}

PoseEstimate Unicycle::Pose() const {
  PoseEstimate p;
  p.t_s = t;
  p.X_WV = Eigen::Isometry3d::Identity();
  p.X_WV.translation() = Eigen::Vector3d(x, y, 0.0);
  p.X_WV.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.yaw_rad = yaw;
  p.speed_mps = v;
  p.yaw_rate_radps = w;
  p.covariance_xy_yaw = 1e-8 * Eigen::Matrix3d::Identity();  // the pose is exact: a centimetre-free sigma
  return p;
}

}  // namespace lagr::planner::testing
