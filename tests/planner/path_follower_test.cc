#include "planner/driving/path_follower.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

using testing::Unicycle;

// Drives the unicycle along `path` at 20 Hz until within 0.3 m of its end or t_max.
struct Drive {
  Unicycle car;
  double max_speed = 0.0;
  bool turned_in_place = false;
  double max_abs_wheel = 0.0;
  void Run(const Path& path, double t_max, const CostMap* map = nullptr) {
    PathFollower f{PathFollowerOptions{}, RobotDescription{}};
    while (car.t < t_max && (car.position() - path.points_W_m.back()).norm() > 0.3) {
      const FollowerOutput o = f.Update(car.Pose(), path, map, 1.3);
      turned_in_place |= o.turning_in_place;
      max_abs_wheel = std::max({max_abs_wheel, std::abs(o.command.left_mps), std::abs(o.command.right_mps)});
      car.Step(o.command, 0.05);
      max_speed = std::max(max_speed, car.v);
    }
  }
};

TEST(PathFollowerTest, ReachesTheGoalOfAnLShapedPath) {
  Drive d;
  const Path path{{{0, 0}, {10, 0}, {10, 8}}};
  d.Run(path, 60.0);
  EXPECT_LT((d.car.position() - Eigen::Vector2d(10, 8)).norm(), 0.31) << "stopped at " << d.car.x << ", " << d.car.y;
  EXPECT_LT(d.car.t, 25.0) << "18 m at up to 1.3 m/s";
  EXPECT_LE(d.max_abs_wheel, 1.3 + 1e-12);
  EXPECT_GT(d.max_speed, 1.2);
}

TEST(PathFollowerTest, TurnsInPlaceWhenTheGoalIsBehind) {
  PathFollower f{PathFollowerOptions{}, RobotDescription{}};
  Unicycle car;
  car.yaw = 0.0;
  const Path behind{{{0, 0}, {-8, 0.5}}};
  const FollowerOutput o = f.Update(car.Pose(), behind, nullptr, 1.3);
  EXPECT_TRUE(o.turning_in_place);
  EXPECT_NEAR(o.command.left_mps, -o.command.right_mps, 1e-12) << "wheels opposite: no forward speed";
  EXPECT_GT(o.command.right_mps, 0.0) << "the path is to the left-behind: turn counter-clockwise";
  Drive d;
  d.Run(behind, 30.0);
  EXPECT_TRUE(d.turned_in_place);
  EXPECT_LT((d.car.position() - Eigen::Vector2d(-8, 0.5)).norm(), 0.31);
}

TEST(PathFollowerTest, SlowsInCostlyCells) {
  const CostMap m = testing::RawMap(20, 4).Box(0, 0, 20, 4, 3.0f).Build(testing::NoInflation());
  PathFollower f{PathFollowerOptions{}, RobotDescription{}};
  Unicycle car;
  car.y = 2.0;
  const Path path{{{0, 2}, {19, 2}}};
  const double free_v = f.Update(car.Pose(), path, nullptr, 1.3).speed_mps;
  const double rough_v = f.Update(car.Pose(), path, &m, 1.3).speed_mps;
  EXPECT_NEAR(free_v, 1.3, 1e-9);
  EXPECT_NEAR(rough_v, 0.65, 1e-9) << "cost 3 = slow_cost halves the speed";
}

// A path bending round a wall's corner 0.45 m off it: plain pure pursuit cuts
// the bend and brings the centre within a half-width (0.35 m) of the corner,
// so the body strikes it; with the map the chord stays out of the inflated
// lethal cells and the centre keeps its distance.
TEST(PathFollowerTest, DoesNotCutACornerThroughAWall) {
  // A wall x 0..4, y 0..4, inflated by the default 0.35 m.
  const CostMap m = testing::RawMap(10, 10).Box(0, 0, 4, 4, testing::kLethal).Build(CostMapOptions{});
  const Path path{{{0.5, 4.45}, {4.45, 4.45}, {4.45, 0.2}}};
  const auto clearance = [](double x, double y) {  // centre to the wall box
    return std::hypot(std::max(0.0, x - 4.0), std::max(0.0, y - 4.0));
  };
  for (const bool with_map : {false, true}) {
    Unicycle car;
    car.x = 0.5;
    car.y = 4.45;
    PathFollower f{PathFollowerOptions{}, RobotDescription{}};
    double closest_m = 1e9;
    while (car.t < 30.0 && car.y > 1.0) {
      const FollowerOutput o = f.Update(car.Pose(), path, with_map ? &m : nullptr, 1.3);
      car.Step(o.command, 0.05);
      closest_m = std::min(closest_m, clearance(car.x, car.y));
    }
    EXPECT_LT(car.y, 1.01) << "did not get down the path: stopped at " << car.x << ", " << car.y;
    if (with_map) {
      EXPECT_GE(closest_m, 0.3) << "the centre came within " << closest_m << " m of the corner";
    } else {
      EXPECT_LT(closest_m, 0.3) << "the test's corner is too easy: plain pure pursuit kept " << closest_m << " m";
    }
  }
}

// The vehicle faces a wall 0.5 m ahead (cell centres) and its path leads back
// the way it came. A turn there would swing the 1.2 m body's corners (0.69 m
// out) into the wall; with turn_clearance_m 0.7 it first backs off, straight,
// until the wall is 0.7 m away, and only then turns.
TEST(PathFollowerTest, BacksOffAWallBeforeTurningWhenAskedForClearance) {
  const CostMap m = testing::RawMap(10, 4).Box(5.4, 0, 6, 4, testing::kLethal).Build(CostMapOptions{});
  const Path back{{{5, 2}, {0, 2.3}}};
  const auto first_turn_x = [&](double clearance_m, bool* backed_up) {
    PathFollowerOptions options;
    options.turn_clearance_m = clearance_m;
    PathFollower f{options, RobotDescription{}};
    Unicycle car;
    car.x = 5.0;
    car.y = 2.0;
    *backed_up = false;
    while (car.t < 10.0) {
      const FollowerOutput o = f.Update(car.Pose(), back, &m, 1.3);
      if (o.turning_in_place) return car.x;
      if (o.clearing_for_turn) {
        *backed_up = true;
        EXPECT_LT(o.speed_mps, 0.0) << "the room is behind";
        EXPECT_NEAR(o.command.left_mps, o.command.right_mps, 1e-12) << "straight back";
      }
      car.Step(o.command, 0.05);
    }
    return 1e9;
  };
  bool backed_up = false;
  EXPECT_NEAR(first_turn_x(0.0, &backed_up), 5.0, 1e-9) << "without clearance it turns where it stands";
  EXPECT_FALSE(backed_up);
  const double x = first_turn_x(0.7, &backed_up);
  EXPECT_TRUE(backed_up);
  // The wall's nearest cell centre is at x = 5.5; turning starts 0.7 m from it,
  // give or take a step of the 20 Hz loop at a quarter of the top speed.
  EXPECT_NEAR(5.5 - x, 0.7, 0.03) << "turned at x = " << x;
}

// A follower whose turns wait for 0.7 m of room, the vehicle at (5, 1.9)
// heading east, its path behind it and to the right: a clockwise turn.
struct TurnForRoom {
  static PathFollowerOptions Options() {
    PathFollowerOptions o;
    o.turn_clearance_m = 0.7;
    return o;
  }
  TurnForRoom() {
    car.x = 5.0;
    car.y = 1.9;
  }
  FollowerOutput Update(const CostMap& m) { return follower.Update(car.Pose(), back, &m, 1.3); }
  PathFollower follower{Options(), RobotDescription{}};
  Unicycle car;
  const Path back{{{5, 1.9}, {0, 1.6}}};
};

// Beside a wall along the heading (a ditch alongside, on its lip) no straight
// step gains room, but an arc that already turns the way the turn will, away
// from the wall, does: the vehicle makes that one first.
TEST(PathFollowerTest, ArcsAwayFromAWallAlongsideBeforeTurning) {
  const CostMap m = testing::RawMap(10, 4).Box(0, 2.4, 10, 4, testing::kLethal).Build(CostMapOptions{});
  TurnForRoom d;
  const FollowerOutput o = d.Update(m);
  EXPECT_TRUE(o.clearing_for_turn);
  EXPECT_GT(o.speed_mps, 0.0) << "forward";
  EXPECT_LT(o.yaw_rate_radps, 0.0) << "turning clockwise already, the front away from the wall";
  d.car.Step(o.command, 0.05);
  for (int k = 0; k < 60; ++k) {
    const FollowerOutput next = d.Update(m);
    if (next.turning_in_place) break;
    d.car.Step(next.command, 0.05);
  }
  EXPECT_LT(d.car.y, 1.9 - 0.05) << "the centre should move off the wall before the turn: y = " << d.car.y;
}

// Room is not always to be had: midway along a corridor every move brings
// one wall nearer, and the vehicle turns where it stands.
TEST(PathFollowerTest, TurnsWhereItStandsWhenNoMoveGainsClearance) {
  const CostMap m = testing::RawMap(10, 4)
                        .Box(0, 2.4, 10, 4, testing::kLethal)
                        .Box(0, 0, 10, 1.4, testing::kLethal)
                        .Build(CostMapOptions{});
  TurnForRoom d;
  const FollowerOutput o = d.Update(m);
  EXPECT_TRUE(o.turning_in_place);
  EXPECT_FALSE(o.clearing_for_turn);
}

}  // namespace
}  // namespace lagr::planner
