#include "perception/obstacles/steep_ground_marker.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

namespace lagr::perception {
namespace {

// A hand-made range image of cols x rows points, every step_m over x from 0.5
// m (the bottom row) and y from -1.5 m, each at range range_m and height
// z_of(x, y), called in the image's memory order (rows top-down).
template <class HeightOf>
RangeImage GridRange(int cols, int rows, double step_m, float range_m, HeightOf z_of) {
  RangeImage r;
  r.width = cols;
  r.height = rows;
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.points_V.resize(n);
  r.points_W.resize(n);
  r.state.assign(n, RangeState::kNear);
  r.range_m.assign(n, range_m);
  for (int v = 0; v < r.height; ++v)
    for (int u = 0; u < r.width; ++u) {
      const double x = 0.5 + step_m * (r.height - 1 - v), y = -1.5 + step_m * u;
      r.points_V[r.index(u, v)] = r.points_W[r.index(u, v)] = Eigen::Vector3d(x, y, z_of(x, y)).cast<float>();
    }
  return r;
}

// A plane rising at slope_deg along +x from x = 2 m (level before it),
// sampled every 5 cm over x in [0.5, 5] and y in [-1.5, 1.5], every point
// GROUND, with uniform height scatter of +-scatter_m.
RangeImage Plane(double slope_deg, double scatter_m, std::vector<PointLabel>* labels, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-scatter_m, scatter_m);
  RangeImage r = GridRange(61, 91, 0.05, 3.0f, [&](double x, double) {
    return std::max(0.0, x - 2.0) * std::tan(slope_deg * M_PI / 180.0) + jitter(rng);
  });
  labels->assign(r.points_V.size(), PointLabel::kGround);
  return r;
}

// Share of the GROUND points with x beyond 2.6 m (on the incline, whose
// patches hold no level ground) the marker made OBSTACLE, and of those
// before 1.4 m (level, patches without incline).
struct Shares {
  double incline = 0, level = 0;
};
Shares MarkPlane(double slope_deg, double scatter_m, const PerceptionOptions& options = {}) {
  std::vector<PointLabel> labels;
  const RangeImage r = Plane(slope_deg, scatter_m, &labels);
  SteepGroundMarker marker(options);
  marker.Mark(r, &labels);
  int incline = 0, incline_obstacle = 0, level = 0, level_obstacle = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const float x = r.points_V[i].x();
    const bool obstacle = labels[i] == PointLabel::kObstacle;
    if (x > 2.6f) ++incline, incline_obstacle += obstacle;
    if (x < 1.4f) ++level, level_obstacle += obstacle;
  }
  SteepGroundMarker::Fit fit;
  marker.FitAt(4.0, 0.0, &fit);
  Shares s{static_cast<double>(incline_obstacle) / incline, static_cast<double>(level_obstacle) / level};
  std::printf("[ seen     ] %.0f deg, scatter %.2f m: fit at x 4 m %.1f deg, RMS %.3f m, %d points; OBSTACLE %.1f %% "
              "of the incline, %.1f %% of the level part\n",
              slope_deg, scatter_m, fit.slope_deg, fit.rms_m, fit.points, 100 * s.incline, 100 * s.level);
  return s;
}

TEST(SteepGroundMarkerTest, AFaceSteeperThanTheClimbLimitIsObstacleAndTheLevelGroundBeforeItIsNot) {
  // All but the patches at the image's edges, which hold too few cells.
  const Shares s = MarkPlane(35.0, 0.02);
  EXPECT_GT(s.incline, 0.85);
  EXPECT_DOUBLE_EQ(s.level, 0.0);
}

TEST(SteepGroundMarkerTest, AClimbableSlopeIsLeftGround) {
  const Shares s = MarkPlane(20.0, 0.02);
  EXPECT_DOUBLE_EQ(s.incline, 0.0);
  EXPECT_DOUBLE_EQ(s.level, 0.0);
}

TEST(SteepGroundMarkerTest, RaggedLevelGroundIsNotAFace) {
  // Grass blades' scatter (+-0.3 m, RMS 0.17 m) on level ground: the cells'
  // median heights stay level (and on an incline the fit's RMS exceeds
  // slope_fit_max_rms_m, so ragged steep ground is left to the column scan).
  const Shares level = MarkPlane(0.0, 0.3);
  EXPECT_DOUBLE_EQ(level.incline, 0.0);
  EXPECT_DOUBLE_EQ(level.level, 0.0);
}

TEST(SteepGroundMarkerTest, TheThresholdIsTheSettingAnd90TurnsItOff) {
  PerceptionOptions o;
  o.max_climb_slope_deg = 40.0;
  EXPECT_DOUBLE_EQ(MarkPlane(35.0, 0.02, o).incline, 0.0);
  o.max_climb_slope_deg = 30.0;
  EXPECT_GT(MarkPlane(35.0, 0.02, o).incline, 0.85);
  o.max_climb_slope_deg = 90.0;
  EXPECT_DOUBLE_EQ(MarkPlane(60.0, 0.02, o).incline, 0.0);
}

TEST(SteepGroundMarkerTest, ObstaclePointsTakeNoPartAndStayObstacle) {
  std::vector<PointLabel> labels;
  const RangeImage r = Plane(35.0, 0.02, &labels);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (r.points_V[i].x() > 2.0f) labels[i] = PointLabel::kObstacle;
  SteepGroundMarker marker{PerceptionOptions{}};
  EXPECT_EQ(marker.Mark(r, &labels), 0) << "only level GROUND points were left to fit";
}


// A bank's convex edge as the column scan leaves it on `ford`: level ground to
// x = 2 m, then a face falling away at 40 deg, GROUND down to 0.3 m below the
// lip (where an image column crossing the bank obliquely follows it down) and
// OBSTACLE beyond, sampled every 2.5 cm from x = 0.5 to 3.5 m, y in [-1.5,
// 1.5] (about 64 points a cell, as stereo gives within 3 m).
struct EdgeShares {
  double upper_bank = 0, level = 0;
};
EdgeShares MarkBankEdge(const PerceptionOptions& options, double slope_deg = 40.0) {
  const RangeImage r = GridRange(121, 121, 0.025, 2.5f, [&](double x, double) {
    return -std::max(0.0, x - 2.0) * std::tan(slope_deg * M_PI / 180.0);
  });
  const std::size_t n = r.points_V.size();
  std::vector<PointLabel> labels(n, PointLabel::kGround);
  for (std::size_t i = 0; i < n; ++i)
    if (r.points_V[i].z() < -0.3f) labels[i] = PointLabel::kObstacle;
  SteepGroundMarker marker(options);
  marker.Mark(r, &labels);
  int upper = 0, upper_obstacle = 0, level = 0, level_obstacle = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = r.points_V[i];
    const bool obstacle = labels[i] == PointLabel::kObstacle;
    // Away from the image's sides, whose cells hold too few points.
    if (p.x() > 2.0f && p.z() >= -0.3f && std::fabs(p.y()) < 1.2f) ++upper, upper_obstacle += obstacle;
    if (p.x() < 1.4f) ++level, level_obstacle += obstacle;
  }
  return {static_cast<double>(upper_obstacle) / upper, static_cast<double>(level_obstacle) / level};
}

TEST(SteepGroundMarkerTest, TheEdgeTestMarksTheUpperBankThePlaneFitLeavesGround) {
  const EdgeShares off = MarkBankEdge(PerceptionOptions{});
  EXPECT_LT(off.upper_bank, 0.2) << "the plane over 1 m bends at the lip: its RMS rules the face out";
  PerceptionOptions o;
  o.steep_edge_baseline_m = 0.4;
  const EdgeShares on = MarkBankEdge(o);
  std::printf("[ seen     ] upper bank OBSTACLE: %.1f %% without the edge test, %.1f %% with it\n", 100 * off.upper_bank,
              100 * on.upper_bank);
  EXPECT_DOUBLE_EQ(on.upper_bank, 1.0);
  EXPECT_DOUBLE_EQ(on.level, 0.0) << "level ground 0.6 m or more before the lip stays GROUND";
}

TEST(SteepGroundMarkerTest, TheEdgeTestLeavesAClimbableDescentAndARiseGround) {
  PerceptionOptions o;
  o.steep_edge_baseline_m = 0.4;
  EXPECT_DOUBLE_EQ(MarkBankEdge(o, 20.0).upper_bank, 0.0) << "a 20 deg descent is climbable";
  EXPECT_DOUBLE_EQ(MarkBankEdge(o, 20.0).level, 0.0);
  // Level ground with a 35 deg face rising from it (the plane fit's case): no
  // downward edge from ground at the vehicle's level, so only the fit speaks.
  EXPECT_DOUBLE_EQ(MarkPlane(0.0, 0.02, o).level, 0.0);
  EXPECT_DOUBLE_EQ(MarkPlane(20.0, 0.02, o).incline, 0.0);
}

}  // namespace
}  // namespace lagr::perception
