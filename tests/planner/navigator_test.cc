#include "planner/driving/navigator.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

using testing::Unicycle;

// A closed loop: the navigator drives a kinematic unicycle at 20 Hz in a world
// with one true wall (an axis-aligned box) that the vehicle only knows about
// if told. The front bumper (0.6 m ahead of the centre) presses on contact and
// the wall blocks the motion that would push into it.
class NavigatorLoop : public ::testing::Test {
 protected:
  struct Box { double x0, y0, x1, y1; };
  NavigatorLoop() : wm_(WorldModel::ForCourse(WorldModelOptions{}, {3, 10}, {25, 10})) {
    car_.x = 3.0;
    car_.y = 10.0;
  }
  bool InWall(const Eigen::Vector2d& p) const {
    return p.x() >= wall_.x0 && p.x() <= wall_.x1 && p.y() >= wall_.y0 && p.y() <= wall_.y1;
  }
  Eigen::Vector2d Bumper(const Unicycle& c) const {
    return c.position() + 0.6 * Eigen::Vector2d(std::cos(c.yaw), std::sin(c.yaw));
  }
  // Tells the world model about the wall as the learner would (every 0.2 m);
  // "near" evidence, because stereo labels beyond 8 m are dropped.
  TraversabilityEvidence WallEvidence() const {
    TraversabilityEvidence e;
    for (double x = wall_.x0; x <= wall_.x1 + 1e-9; x += 0.2)
      for (double y = wall_.y0; y <= wall_.y1 + 1e-9; y += 0.2)
        e.cells.push_back({{x, y}, 1.0f, EvidenceSource::kLearnedNear});
    return e;
  }
  // The forward IR range of one ranger (side +1 left, -1 right) to the wall's
  // west face, when `ir_sees_wall_`; the rangers sit on the robot's mounts,
  // each turned outward, as on the simulated vehicle.
  double IrRange(double side) const {
    const IrMount m = RobotDescription{}.Ir(side);
    const double ray_yaw = car_.yaw + m.yaw_rad;
    if (!ir_sees_wall_ || std::cos(ray_yaw) < 0.1) return 2.0;
    const Eigen::Vector2d fwd(std::cos(car_.yaw), std::sin(car_.yaw)), left(-fwd.y(), fwd.x());
    const Eigen::Vector2d ray(std::cos(ray_yaw), std::sin(ray_yaw));
    const Eigen::Vector2d b = car_.position() + m.position_V.x() * fwd + m.position_V.y() * left;
    const double d = (wall_.x0 - b.x()) / ray.x();  // along the ray to the face's plane
    const double y = b.y() + d * ray.y();
    return d >= 0.0 && d < 2.0 && y >= wall_.y0 && y <= wall_.y1 ? d : 2.0;
  }
  NavigatorOutput Step(Navigator& nav, std::vector<TraversabilityEvidence> evidence = {}) {
    NavigatorInput in;
    in.pose = car_.Pose();
    in.bumper = {car_.t, pressed_};
    in.ir = {car_.t, IrRange(1.0), IrRange(-1.0), 2.0};
    in.motor = {car_.t, 2.0, 2.0, 0.0};
    in.evidence = std::move(evidence);
    NavigatorOutput out = nav.Step(in);
    Unicycle next = car_;
    next.Step(out.command, 0.05);
    pressed_ = InWall(Bumper(next));
    if (wedged_) {  // neither moves nor turns, whatever it commands
      car_.t = next.t;
    } else if (pressed_) {  // blocked: the wall stops the vehicle where it was
      car_.t = next.t;
      car_.v = 0.0;
    } else {
      car_ = next;
    }
    return out;
  }
  WorldModel wm_;
  Unicycle car_;
  Box wall_{12.0, 4.0, 12.4, 16.0};
  bool pressed_ = false;
  bool ir_sees_wall_ = false;
  bool wedged_ = false;
};

// Facing away from the goal and wedged (after a fall, say): the follower turns
// in place, nothing turns, and after stuck_time_s that is a stuck event and a
// backup, not a turn commanded for ever with the status "driving".
TEST_F(NavigatorLoop, AWedgedVehicleTurningInPlaceIsStuck) {
  car_.yaw = M_PI;
  wedged_ = true;
  Navigator nav(PlannerOptions{}, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
  NavigatorOutput out;
  double turning_s = 0.0;
  while (out.reflex_event != ReflexEvent::kStuck && car_.t < 30.0) {
    out = Step(nav);
    if (out.status == NavigatorStatus::kDriving && out.command.left_mps * out.command.right_mps < 0.0) turning_s += 0.05;
  }
  std::printf("stuck event at t = %.2f s after %.2f s commanding a turn in place\n", car_.t, turning_s);
  ASSERT_EQ(out.reflex_event, ReflexEvent::kStuck) << "turned in place for " << turning_s << " s";
  EXPECT_NEAR(car_.t, PlannerOptions{}.reflexes.stuck_time_s, 0.2);
  EXPECT_GT(turning_s, 0.9 * PlannerOptions{}.reflexes.stuck_time_s);
  EXPECT_EQ(out.status, NavigatorStatus::kBackingUp);
  EXPECT_EQ(nav.hit_count(), 1);
}

// Learn mode's probing (planner/planning/cost_map.h): a wall known only from sensing
// (unfelt model evidence) spanning the whole course is driven into when the
// way round is long; at the odds of a probe paying off (the learner's
// estimate, TraversabilityEvidence) the probe cost rises, and with
// probe_cost 0 (the baseline) the wall is lethal.
class NavigatorProbeTest : public NavigatorLoop {
 protected:
  // The way round either end: about 16 m longer than the 22 m straight line.
  NavigatorProbeTest() { wall_ = {12.0, -5.0, 12.4, 25.0}; }
  // Whether the first plan crosses the wall (x = 12..12.4) or finds none.
  std::optional<bool> FirstPlanCrossesTheWall(double probe_cost, double passable_probability,
                                              double crossing_cost_m = 0.0) {
    PlannerOptions o;
    o.cost_map.probe_cost = probe_cost;
    o.cost_map.probe_crossing_cost_m = crossing_cost_m;
    Navigator nav(o, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
    TraversabilityEvidence e = WallEvidence();
    e.sensed_obstacle_passable_probability = passable_probability;
    Step(nav, {e});
    if (nav.planned_path().empty()) return std::nullopt;
    const Path& plan = nav.planned_path();
    for (double s = 0.0; s <= plan.Length(); s += 0.05)
      if (InWall(plan.PointAt(s))) return true;
    return false;
  }
};

TEST_F(NavigatorProbeTest, ASensedWallIsProbedWhenNothingSaysProbesFail) {
  EXPECT_EQ(FirstPlanCrossesTheWall(6.0, 0.5), std::optional<bool>(true));
}

TEST_F(NavigatorProbeTest, TheOddsOfFailedProbesMakeItLethalInEffect) {
  // 1 in 50: probe cost 6 x 49 per metre, far more than the way round.
  EXPECT_EQ(FirstPlanCrossesTheWall(6.0, 0.02), std::optional<bool>(false));
}

// probe_crossing_cost_m: at 1/m the 0.4 m wall costs little per metre; a
// crossing cost of 8 m is well under the 17 m way round, 40 m well over it,
// and 8 m at odds of 3 against (two probes failed, none paid off) is 24 m.
TEST_F(NavigatorProbeTest, ACrossingCheaperThanTheWayRoundIsProbed) {
  EXPECT_EQ(FirstPlanCrossesTheWall(1.0, 0.5, 8.0), std::optional<bool>(true));
}

TEST_F(NavigatorProbeTest, ACrossingDearerThanTheWayRoundIsNot) {
  EXPECT_EQ(FirstPlanCrossesTheWall(1.0, 0.5, 40.0), std::optional<bool>(false));
}

TEST_F(NavigatorProbeTest, TheCrossingCostRisesWithTheOdds) {
  EXPECT_EQ(FirstPlanCrossesTheWall(1.0, 0.25, 8.0), std::optional<bool>(false));
}

TEST_F(NavigatorProbeTest, ProbeCostZeroKeepsTheWallLethal) {
  EXPECT_EQ(FirstPlanCrossesTheWall(0.0, 0.5), std::optional<bool>(false));
}

TEST_F(NavigatorProbeTest, StuckAtAnIrReturnTellsTheLearnerWhereTheIrReturned) {
  // Probing the unknown wall: the IR (which marks what it sees, but that is
  // sensing, not feeling) holds the vehicle off it until it counts as stuck.
  ir_sees_wall_ = true;
  PlannerOptions o;
  o.cost_map.probe_cost = 6.0;
  Navigator nav(o, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
  NavigatorOutput out;
  while (out.reflex_event != ReflexEvent::kStuck && car_.t < 120) out = Step(nav);  // bumps may come first
  ASSERT_EQ(out.reflex_event, ReflexEvent::kStuck) << "the IR should hold the vehicle off the wall; at " << car_.x;
  ASSERT_GE(out.learner_feedback.size(), 1u) << "the IR holding the vehicle returned somewhere";
  ASSERT_LE(out.learner_feedback.size(), 2u) << "at most one point per IR sensor";
  for (const CellEvidence& c : out.learner_feedback) {
    EXPECT_NEAR(c.position_W_m.x(), 12.0, 0.1) << "the IR return is on the wall's face";
    EXPECT_EQ(c.source, EvidenceSource::kStall);
  }
}

// The world model's IR rays start at the robot's IR mounts and point the way
// each ranger is turned (here 30 degrees outward), not straight ahead.
TEST_F(NavigatorLoop, IrRaysStartAtTheRobotsMountsAndTurnOutward) {
  RobotDescription robot;
  robot.ir.outward_angle_deg = 30.0;
  Navigator nav(PlannerOptions{}, robot, &wm_, {25, 10}, 42, 0.0);
  NavigatorInput in;
  in.pose = car_.Pose();  // at (3, 10), heading east
  in.ir = {car_.t, 0.5, 1.0, 1.0};  // the left ranger sees something 0.5 m off; the right nothing
  nav.Step(in);
  const IrMount left = robot.Ir(1.0);
  ASSERT_NEAR(left.yaw_rad, 30.0 * M_PI / 180.0, 1e-12);
  const Eigen::Vector2d origin = car_.position() + left.position_V.head<2>();
  const Eigen::Vector2d hit = origin + 0.5 * Eigen::Vector2d(std::cos(left.yaw_rad), std::sin(left.yaw_rad));
  const auto hit_cell = wm_.geometry().CellOf(hit);
  ASSERT_TRUE(hit_cell.has_value());
  const std::optional<float> p_hit = wm_.ObstacleProbability(hit_cell->ix, hit_cell->iy);
  ASSERT_TRUE(p_hit.has_value()) << "nothing marked where the left ray returned, " << hit.transpose();
  EXPECT_GT(*p_hit, 0.5f);
  // Straight ahead of a mount 0.25 m aside (the old assumption) nothing returned.
  const auto ahead_cell = wm_.geometry().CellOf(car_.position() + Eigen::Vector2d(0.6 + 0.5, 0.25));
  ASSERT_TRUE(ahead_cell.has_value());
  ASSERT_NE(ahead_cell->iy, hit_cell->iy);
  const std::optional<float> p_ahead = wm_.ObstacleProbability(ahead_cell->ix, ahead_cell->iy);
  EXPECT_TRUE(!p_ahead.has_value() || *p_ahead < 0.5f);
  // The right ranger's free ray turns right: the cell 0.9 m along it is observed free.
  const IrMount right = robot.Ir(-1.0);
  const Eigen::Vector2d free = car_.position() + right.position_V.head<2>() +
                               0.9 * Eigen::Vector2d(std::cos(right.yaw_rad), std::sin(right.yaw_rad));
  const auto free_cell = wm_.geometry().CellOf(free);
  ASSERT_TRUE(free_cell.has_value());
  const std::optional<float> p_free = wm_.ObstacleProbability(free_cell->ix, free_cell->iy);
  ASSERT_TRUE(p_free.has_value()) << free.transpose();
  EXPECT_LT(*p_free, 0.5f);
}

// The output says what the reflexes saw and allowed (for traces): the nearer
// IR range that returned, and the IR's speed cap, linear from the top speed
// at ir_slow_m down to 0 at ir_stop_m.
TEST_F(NavigatorLoop, OutputCarriesTheNearerIrRangeAndTheSpeedCapItSets) {
  const PlannerOptions options;
  const double top_mps = RobotDescription{}.drive.max_speed_mps;
  Navigator nav(options, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
  NavigatorInput in;
  in.pose = car_.Pose();
  in.ir = {car_.t, 1.5, 2.0, 2.0};  // the left ranger 1.5 m off, beyond ir_slow_m; the right nothing
  NavigatorOutput out = nav.Step(in);
  ASSERT_TRUE(out.ir_range_m.has_value());
  EXPECT_DOUBLE_EQ(*out.ir_range_m, 1.5);
  EXPECT_DOUBLE_EQ(out.speed_limit_mps, top_mps);
  const double mid_m = 0.5 * (options.reflexes.ir_slow_m + options.reflexes.ir_stop_m);
  in.pose.t_s = in.ir.t_s = 0.05;
  in.ir.left_range_m = 1.2;
  in.ir.right_range_m = mid_m;
  out = nav.Step(in);
  ASSERT_TRUE(out.ir_range_m.has_value());
  EXPECT_DOUBLE_EQ(*out.ir_range_m, mid_m);
  EXPECT_NEAR(out.speed_limit_mps, 0.5 * top_mps, 1e-9);
  in.pose.t_s = in.ir.t_s = 0.10;
  in.ir.left_range_m = in.ir.right_range_m = 2.0;  // at max_range_m: nothing returned
  out = nav.Step(in);
  EXPECT_FALSE(out.ir_range_m.has_value()) << *out.ir_range_m;
  EXPECT_DOUBLE_EQ(out.speed_limit_mps, top_mps);
}

// Arrival is declared only where the referee would agree: inside the goal
// tolerance by more than the margin for the estimate's error. A pose estimate
// 1.0 m from the goal (inside the 1.5 m tolerance) with a 0.1 m sigma lies
// outside 1.5 - 0.75 - 3 x 0.1 = 0.45 m: the robot drives on; at 0.4 m it stops.
TEST_F(NavigatorLoop, ArrivalNeedsTheToleranceLessTheMarginForThePoseError) {
  PlannerOptions o;
  o.navigator.goal_tolerance_m = 1.5;
  o.navigator.arrival_margin_m = 0.75;
  o.navigator.arrival_sigmas = 3.0;
  const Eigen::Vector2d goal(25, 10);
  Navigator nav(o, RobotDescription{}, &wm_, goal, 42, 0.0);
  PoseEstimate pose = car_.Pose();
  pose.covariance_xy_yaw = Eigen::Vector3d(0.01, 0.004, 1e-4).asDiagonal();  // sigma 0.1 m east, the worst axis
  EXPECT_NEAR(nav.ArrivalRadiusM(pose), 0.45, 1e-12);
  auto at = [&](double to_goal_m) {
    NavigatorInput in;
    in.pose = pose;
    in.pose.X_WV.translation().head<2>() = goal - Eigen::Vector2d(to_goal_m, 0.0);
    in.ir = {in.pose.t_s, 2.0, 2.0, 2.0};
    return nav.Step(in).status;
  };
  EXPECT_NE(at(1.0), NavigatorStatus::kReachedGoal) << "inside the tolerance but not inside tolerance - margin";
  EXPECT_NE(at(0.5), NavigatorStatus::kReachedGoal);
  // A less certain estimate needs to be closer still: sigma 0.2 m leaves 0.15 m.
  pose.covariance_xy_yaw(1, 1) = 0.04;
  EXPECT_NEAR(nav.ArrivalRadiusM(pose), 0.15, 1e-12);
  EXPECT_NE(at(0.4), NavigatorStatus::kReachedGoal);
  pose.covariance_xy_yaw(1, 1) = 0.004;
  EXPECT_EQ(at(0.4), NavigatorStatus::kReachedGoal);
}

TEST_F(NavigatorLoop, ReachesTheGoalAroundAKnownWall) {
  Navigator nav(PlannerOptions{}, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
  NavigatorOutput out = Step(nav, {WallEvidence()});
  int hits = 0;
  while (out.status != NavigatorStatus::kReachedGoal && out.status != NavigatorStatus::kTimedOut && car_.t < 120) {
    out = Step(nav);
    hits += out.reflex_event != ReflexEvent::kNone;
  }
  EXPECT_EQ(out.status, NavigatorStatus::kReachedGoal) << ToString(out.status) << " at " << car_.x << ", " << car_.y;
  EXPECT_EQ(hits, 0) << "a known wall should never be hit";
  EXPECT_LT(car_.t, 40.0) << "about 27 m around the wall at up to 1.3 m/s";
  EXPECT_GT(nav.driven_path().Length(), 24.0);
}

TEST_F(NavigatorLoop, SameSeedDrivesTheSameRunAndTheTimeLimitEndsIt) {
  auto run = [this](double limit_s) {
    WorldModel wm = WorldModel::ForCourse(WorldModelOptions{}, {3, 10}, {25, 10});
    car_ = Unicycle{};
    car_.x = 3.0;
    car_.y = 10.0;
    pressed_ = false;
    PlannerOptions o;
    o.navigator.time_limit_s = limit_s;
    Navigator nav(o, RobotDescription{}, &wm, {25, 10}, 7, 0.0);
    NavigatorOutput out = Step(nav, {WallEvidence()});
    while (out.status != NavigatorStatus::kTimedOut && out.status != NavigatorStatus::kReachedGoal) out = Step(nav);
    return std::make_pair(nav.driven_path(), out.status);
  };
  const auto a = run(8.0), b = run(8.0);
  EXPECT_EQ(a.second, NavigatorStatus::kTimedOut);
  EXPECT_NEAR(car_.t - 0.05, 8.0, 0.051) << "the run ends on the first step at or past 8 s (the plant steps once more)";
  EXPECT_EQ(a.first, b.first) << "same world and seed must drive bit-identically";
  EXPECT_GT(a.first.Length(), 7.0);
}

// A tilt past tip_angle_deg held for tip_time_s ends the run (tipped, no more
// commands); a shorter lurch, or a steep grade under the limit, does not.
TEST_F(NavigatorLoop, TiltPastTheTipAngleForTheTipTimeEndsTheRunTipped) {
  Navigator nav(PlannerOptions{}, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
  const auto step = [&](double t, double roll_deg, double pitch_deg) {
    NavigatorInput in;
    car_.t = t;
    in.pose = car_.Pose();
    in.pose.X_WV.linear() = (Eigen::AngleAxisd(car_.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
    in.bumper = {t, false};
    in.ir = {t, 2.0, 2.0, 2.0};
    in.motor = {t, 2.0, 2.0, 0.0};
    return nav.Step(in);
  };
  double t = 0.0;
  for (; t < 3.0; t += 0.05) EXPECT_NE(step(t, 40.0, 20.0).status, NavigatorStatus::kTipped) << "a 40/20 deg grade at " << t;
  for (double t1 = t + 1.5; t < t1; t += 0.05) EXPECT_NE(step(t, 80.0, 0.0).status, NavigatorStatus::kTipped) << "a 1.5 s lurch";
  step(t, 10.0, 0.0);
  t += 0.05;
  const double over_s = t;
  NavigatorOutput out;
  for (; t < over_s + 3.0 && out.status != NavigatorStatus::kTipped; t += 0.05) out = step(t, 5.0, 95.0);
  EXPECT_EQ(out.status, NavigatorStatus::kTipped);
  EXPECT_NEAR(t - 0.05 - over_s, 2.0, 0.051) << "tipped after tip_time_s on its end";
  EXPECT_EQ(out.command.left_mps, 0.0);
  EXPECT_TRUE(Navigator::Ended(out.status));
  EXPECT_EQ(step(t, 0.0, 0.0).status, NavigatorStatus::kTipped) << "the run stays over";
  EXPECT_STREQ(ToString(NavigatorStatus::kTipped), "tipped");
}

TEST_F(NavigatorLoop, BumperHitBacksUpAboutAMetreAndTheNextPlanAvoidsTheHitCell) {
  Navigator nav(PlannerOptions{}, RobotDescription{}, &wm_, {25, 10}, 42, 0.0);
  NavigatorOutput out;
  while (out.reflex_event != ReflexEvent::kBumper && car_.t < 30) out = Step(nav);
  ASSERT_EQ(out.reflex_event, ReflexEvent::kBumper) << "the unknown wall was never hit; at " << car_.x;
  ASSERT_FALSE(out.learner_feedback.empty()) << "the learner must be told about the hit";
  const Eigen::Vector2d hit_at = car_.position();
  const Eigen::Vector2d hit_cell = out.learner_feedback[out.learner_feedback.size() / 2].position_W_m;
  EXPECT_NEAR(hit_cell.x(), 12.0, 0.25) << "the marked cell is at the bumper, on the wall's face";
  double farthest = 0.0;
  while (car_.t < 60) {
    out = Step(nav);
    farthest = std::max(farthest, (car_.position() - hit_at).norm());
    if (out.status != NavigatorStatus::kBackingUp) break;
  }
  EXPECT_NEAR(farthest, 1.0, 0.1) << "backed up " << farthest << " m";
  EXPECT_LT(car_.x, hit_at.x()) << "backing goes away from the wall";
  ASSERT_TRUE(out.replan.planned) << "the backup must end in a replan";
  ASSERT_NE(nav.cost_map(), nullptr);
  EXPECT_TRUE(nav.cost_map()->IsLethalAt(hit_cell));
  const Path& plan = nav.planned_path();
  ASSERT_FALSE(plan.empty());
  EXPECT_TRUE(ExactPathCost(*nav.cost_map(), plan.Suffix(0.5)).has_value());
  const double s = plan.ClosestArcLength(hit_cell);
  EXPECT_GT((plan.PointAt(s) - hit_cell).norm(), 0.35) << "the new plan passes over the hit cell";
}

}  // namespace
}  // namespace lagr::planner
