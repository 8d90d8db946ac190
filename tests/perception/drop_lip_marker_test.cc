#include "perception/obstacles/drop_lip_marker.h"

#include <cstdio>

#include <gtest/gtest.h>

namespace lagr::perception {
namespace {

// Hand-made columns as a camera at (0, 0, 1) sees level ground up to a lip at
// x = lip_x_m, then (when drop_m > 0) ground drop_m lower from x = far_x_m on:
// rows bottom-up, 2 cm apart on the near ground, 10 cm apart beyond.
RangeImage Ledge(double lip_x_m, double far_x_m, double drop_m, int columns = 12) {
  std::vector<Eigen::Vector3f> column;
  for (double x = 0.8; x <= lip_x_m + 1e-9; x += 0.02) column.emplace_back(x, 0.0f, 0.0f);
  for (double x = far_x_m; x <= far_x_m + 3.0; x += 0.1) column.emplace_back(x, 0.0f, -drop_m);
  RangeImage r;
  r.width = columns;
  r.height = static_cast<int>(column.size());
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.points_V.resize(n);
  r.points_W.resize(n);
  r.state.resize(n);
  r.range_m.resize(n);
  r.X_VC.translation() = Eigen::Vector3d(0, 0, 1);
  for (int k = 0; k < r.height; ++k)
    for (int u = 0; u < r.width; ++u) {
      const std::size_t i = r.index(u, r.height - 1 - k);
      Eigen::Vector3f p = column[k];
      p.y() = 0.05f * u;
      r.points_V[i] = r.points_W[i] = p;
      r.range_m[i] = (p - Eigen::Vector3f(0, 0, 1)).norm();
      r.state[i] = r.range_m[i] <= 6.5f ? RangeState::kNear : RangeState::kFar;
    }
  return r;
}

int Marked(const RangeImage& r, const std::vector<PointLabel>& labels, float lo_x, float hi_x) {
  int c = 0;
  for (std::size_t i = 0; i < labels.size(); ++i)
    c += labels[i] == PointLabel::kObstacle && r.points_V[i].x() >= lo_x && r.points_V[i].x() < hi_x;
  return c;
}

TEST(DropLipMarkerTest, TheLipOfAHiddenDropAndItsMarginAreObstacle) {
  const RangeImage r = Ledge(4.0, 8.5, 1.0);  // the far ground's first points beyond the reliable range
  std::vector<PointLabel> labels(r.state.size(), PointLabel::kNone);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (r.state[i] == RangeState::kNear) labels[i] = PointLabel::kGround;
  DropLipMarker marker{PerceptionOptions{}};
  const int lips = marker.Mark(r, &labels);
  const int margin = Marked(r, labels, 3.39f, 4.01f), before = Marked(r, labels, 0.0f, 3.39f);
  std::printf("[ seen     ] %d lips, %d OBSTACLE pixels within 0.6 m of the lip, %d before\n", lips, margin, before);
  // Every column but the outermost at each side (too few neighbours to support theirs).
  EXPECT_EQ(lips, r.width - 2);
  EXPECT_GE(margin, (r.width - 2) * 30);  // x = 3.42 (3.40 on the margin's edge), ..., 4.00
  EXPECT_LE(margin, (r.width - 2) * 31);
  EXPECT_EQ(before, 0);
}

TEST(DropLipMarkerTest, AStepDownOfDOrLessAndLevelGroundHaveNoLip) {
  for (const double drop : {0.0, 0.15}) {
    const RangeImage r = Ledge(4.0, 4.6, drop);
    std::vector<PointLabel> labels(r.state.size(), PointLabel::kGround);
    DropLipMarker marker{PerceptionOptions{}};
    EXPECT_EQ(marker.Mark(r, &labels), 0) << "drop " << drop;
  }
}

TEST(DropLipMarkerTest, TheTopOfAnObstacleIsNoLip) {
  // The "lip" is OBSTACLE (a box's top): nothing changes.
  const RangeImage r = Ledge(4.0, 8.5, 1.0);
  std::vector<PointLabel> labels(r.state.size(), PointLabel::kGround);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (r.points_V[i].x() > 3.9f && r.points_V[i].x() <= 4.01f) labels[i] = PointLabel::kObstacle;
  DropLipMarker marker{PerceptionOptions{}};
  EXPECT_EQ(marker.Mark(r, &labels), 0);
}

}  // namespace
}  // namespace lagr::perception
