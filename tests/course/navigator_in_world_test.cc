// The navigator with the vehicle in a small world: real Bullet
// physics (vehicle::SimulatedRobot), the real pose filter fed with the robot's
// GPS, INS and encoder readings, and the real planner::Navigator over a
// planner::WorldModel. No perception: the world model learns only what the
// navigator itself puts in it (driven-over footprint, IR rays, bumper hits).
// The world (tests/data/worlds/low_barrier.yaml) has a 0.27 m kerb across the
// straight line, under the IR rangers, so the first run finds it with the
// bumper, backs up, marks the hit cells and plans around them to the goal
// 20 m away. One drive in the fixture; the cases inspect it. No rendering.
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/planning/cost_map.h"
#include "planner/world_model/grid_geometry.h"
#include "planner/driving/navigator.h"
#include "planner/planning/path.h"
#include "planner/planner_options.h"
#include "planner/world_model/world_model.h"
#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "perception/pose/pose_filter.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/simulated_robot.h"
#include "vehicle/model/vehicle_config.h"

namespace lagr {
namespace {

constexpr double kControlPeriodS = 0.05;  // the course runner's navigator rate
// The kerb in tests/data/worlds/low_barrier.yaml: x -0.15 .. 0.15, y -1 .. 0.5.
constexpr double kKerbWestX = -0.15;
constexpr double kKerbMinY = -1.0;
constexpr double kKerbMaxY = 0.5;
constexpr double kBumperFaceAheadM = 0.6;  // vehicle/lagr.yaml: half the 1.2 m length

struct FirstHit {
  double t_s = 0.0;
  Eigen::Vector2d true_xy_W_m = Eigen::Vector2d::Zero();        // where the bumper hit
  std::optional<Eigen::Vector2d> backup_end_xy_W_m;             // where the backup ended
  std::vector<planner::CellIndex> hit_cells;                    // what the navigator marked
  std::optional<planner::Path> next_plan;                       // first plan made after the hit
  std::vector<bool> lethal_at_next_plan;                        // per hit cell, in that plan's cost map
};

struct DriveOutcome {
  bool reached_goal = false;
  double time_s = 0.0;
  double time_limit_s = 0.0;
  Eigen::Vector2d final_xy_W_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_W_m = Eigen::Vector2d::Zero();
  double goal_tolerance_m = 0.0;
  double start_to_goal_m = 0.0;
  int bumper_hits = 0;  // navigator kBumper events
  planner::GridGeometry map_geometry;  // the world model's grid
  std::string last_status;
  std::optional<FirstHit> first_hit;

  std::string Summary() const {
    std::ostringstream s;
    s << "reached_goal " << reached_goal << " after " << time_s << " s (limit " << time_limit_s << "), final ("
      << final_xy_W_m.x() << ", " << final_xy_W_m.y() << "), goal (" << goal_W_m.x() << ", " << goal_W_m.y()
      << "), bumper hits " << bumper_hits << ", last status " << last_status;
    if (first_hit) {
      s << "; first hit at t " << first_hit->t_s << " s at (" << first_hit->true_xy_W_m.x() << ", "
        << first_hit->true_xy_W_m.y() << "), " << first_hit->hit_cells.size() << " cells marked";
    }
    return s.str();
  }
};

std::string Source(const std::string& rel) { return std::string(LAGR_SOURCE_DIR) + "/" + rel; }

// Drives the course's first run as the onboard stack does (vehicle/onboard/onboard_stack.cc),
// the referee being the true position within the goal tolerance.
DriveOutcome DriveLowBarrier() {
  const sim::World world = sim::LoadWorld(Source("tests/data/worlds/low_barrier.yaml"));
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const std::string vehicle_yaml = Source("vehicle/lagr.yaml");
  const vehicle::VehicleConfig vehicle_config = vehicle::VehicleConfig::LoadFile(vehicle_yaml);
  const vehicle::SensorConfig sensor_config = vehicle::SensorConfig::LoadFile(vehicle_yaml);
  perception::PoseFilter filter(perception::PoseFilterOptions::LoadFile(vehicle_yaml));
  planner::PlannerOptions options = planner::PlannerOptions::LoadFile(Source("planner/planner.yaml"));
  // As the onboard stack: aim well inside the goal circle (the estimate is off by decimetres).
  options.navigator.goal_tolerance_m = 0.5 * world.course.goal_tolerance_m;
  options.navigator.time_limit_s = world.course.time_limit_s;

  vehicle::SimulatedRobot robot(world, heightfield, vehicle_config, sensor_config, world.course.seed);
  planner::WorldModel world_model(
      options.world_model,
      planner::GridGeometry::Covering(world.terrain.min_m, world.terrain.max_m, 0.0, options.world_model.resolution_m));
  const double t0_s = robot.time_s();
  filter.Initialize(t0_s, robot.CourseStartPose());
  planner::Navigator navigator(options, RobotDescription::LoadFile(vehicle_yaml), &world_model, world.course.goal_m, world.course.seed, t0_s);

  DriveOutcome o;
  o.time_limit_s = world.course.time_limit_s;
  o.map_geometry = world_model.geometry();
  o.goal_W_m = world.course.goal_m;
  o.goal_tolerance_m = world.course.goal_tolerance_m;
  o.start_to_goal_m = (world.course.goal_m - world.course.start_m).norm();

  planner::NavigatorInput input;
  WheelCommand command{t0_s, 0.0, 0.0};
  int plans_at_hit = 0;
  bool backing_up_after_first_hit = false;
  const int control_steps = std::max(1, static_cast<int>(std::lround(kControlPeriodS / robot.step_s())));
  const int64_t max_steps = static_cast<int64_t>(std::ceil(world.course.time_limit_s / robot.step_s()));
  for (int64_t step = 1; step <= max_steps; ++step) {
    const vehicle::RobotStepResult s = robot.Step(command);
    if (!s.ok) {
      o.last_status = "physics diverged: " + s.error;
      break;
    }
    if (s.imu) filter.AddImu(*s.imu);
    if (s.encoders) filter.AddEncoders(*s.encoders);
    if (s.gps) filter.AddGps(*s.gps);
    if (s.ir) input.ir = *s.ir;
    if (s.bumper) input.bumper = *s.bumper;
    if (s.motors) input.motor = *s.motors;

    const Eigen::Vector2d xy = robot.true_pose().translation().head<2>();
    o.final_xy_W_m = xy;
    o.time_s = s.t_s - t0_s;
    if ((xy - o.goal_W_m).norm() <= o.goal_tolerance_m) {
      o.reached_goal = true;
      break;
    }
    if (step % control_steps != 0) continue;

    input.pose = filter.Estimate();
    input.pose.t_s = s.t_s;
    const planner::NavigatorOutput out = navigator.Step(input);
    command = out.command;
    command.t_s = s.t_s;
    o.last_status = planner::ToString(out.status);

    if (out.reflex_event == planner::ReflexEvent::kBumper) {
      ++o.bumper_hits;
      if (!o.first_hit) {
        FirstHit hit;
        hit.t_s = s.t_s - t0_s;
        hit.true_xy_W_m = xy;
        for (const CellEvidence& c : out.learner_feedback) {
          if (auto cell = world_model.geometry().CellOf(c.position_W_m)) hit.hit_cells.push_back(*cell);
        }
        o.first_hit = hit;
        plans_at_hit = navigator.replanner().plan_count();
        backing_up_after_first_hit = true;
      }
    }
    if (o.first_hit) {
      FirstHit& hit = *o.first_hit;
      if (backing_up_after_first_hit && out.status != planner::NavigatorStatus::kBackingUp &&
          out.reflex_event == planner::ReflexEvent::kNone) {
        hit.backup_end_xy_W_m = xy;
        backing_up_after_first_hit = false;
      }
      if (!hit.next_plan && navigator.replanner().plan_count() > plans_at_hit && navigator.cost_map() != nullptr) {
        hit.next_plan = navigator.planned_path();
        for (const planner::CellIndex& c : hit.hit_cells) {
          hit.lethal_at_next_plan.push_back(navigator.cost_map()->IsLethal(c.ix, c.iy));
        }
      }
    }
    if (out.status == planner::NavigatorStatus::kReachedGoal || out.status == planner::NavigatorStatus::kTimedOut) {
      break;
    }
  }
  return o;
}

class NavigatorInWorldTest : public ::testing::Test {
 protected:
  static const DriveOutcome& Drive() {
    static const DriveOutcome outcome = DriveLowBarrier();
    return outcome;
  }
  // The first hit, failing the case (not crashing) when there was none.
  static const FirstHit* Hit() {
    const DriveOutcome& o = Drive();
    EXPECT_TRUE(o.first_hit.has_value()) << "the bumper never hit the kerb: " << o.Summary();
    return o.first_hit ? &*o.first_hit : nullptr;
  }
};

TEST_F(NavigatorInWorldTest, ReachesTheGoal20mAwayAroundTheBarrierInTime) {
  const DriveOutcome& o = Drive();
  EXPECT_NEAR(o.start_to_goal_m, 20.0, 1e-9);
  EXPECT_TRUE(o.reached_goal) << o.Summary();
  EXPECT_LE((o.final_xy_W_m - o.goal_W_m).norm(), o.goal_tolerance_m) << o.Summary();
  EXPECT_LT(o.time_s, o.time_limit_s) << o.Summary();
  std::cout << "navigator in world: " << o.Summary() << "\n";
}

TEST_F(NavigatorInWorldTest, SameWorldAndSeedDriveBitIdentically) {
  const DriveOutcome again = DriveLowBarrier();
  const DriveOutcome& o = Drive();
  EXPECT_EQ(again.final_xy_W_m.x(), o.final_xy_W_m.x()) << again.Summary() << " vs " << o.Summary();
  EXPECT_EQ(again.final_xy_W_m.y(), o.final_xy_W_m.y()) << again.Summary() << " vs " << o.Summary();
  EXPECT_EQ(again.time_s, o.time_s);
  EXPECT_EQ(again.bumper_hits, o.bumper_hits);
}

TEST_F(NavigatorInWorldTest, TheBumperFindsTheBarrierAtIt) {
  const FirstHit* hit = Hit();
  if (!hit) return;
  // The footprint centre is half a length behind the bumper face, which touches the kerb's west face.
  EXPECT_NEAR(hit->true_xy_W_m.x(), kKerbWestX - kBumperFaceAheadM, 0.25) << Drive().Summary();
  EXPECT_GE(hit->true_xy_W_m.y(), kKerbMinY - 0.35) << Drive().Summary();
  EXPECT_LE(hit->true_xy_W_m.y(), kKerbMaxY + 0.35) << Drive().Summary();
  EXPECT_FALSE(hit->hit_cells.empty()) << Drive().Summary();
}

TEST_F(NavigatorInWorldTest, BacksUpAboutOneMetreAfterTheFirstHit) {
  const FirstHit* hit = Hit();
  if (!hit) return;
  ASSERT_TRUE(hit->backup_end_xy_W_m.has_value()) << "the backup never ended: " << Drive().Summary();
  const double backed_m = (*hit->backup_end_xy_W_m - hit->true_xy_W_m).norm();
  std::cout << "first hit: backed up " << backed_m << " m\n";
  EXPECT_GE(backed_m, 0.6) << "backed up " << backed_m << " m; " << Drive().Summary();
  EXPECT_LE(backed_m, 1.6) << "backed up " << backed_m << " m; " << Drive().Summary();
  // Backwards: away from the kerb, to the west.
  EXPECT_LT(hit->backup_end_xy_W_m->x(), hit->true_xy_W_m.x() - 0.5) << Drive().Summary();
}

TEST_F(NavigatorInWorldTest, TheHitCellsBecomeLethal) {
  const FirstHit* hit = Hit();
  if (!hit) return;
  ASSERT_TRUE(hit->next_plan.has_value()) << "no plan after the hit: " << Drive().Summary();
  for (std::size_t k = 0; k < hit->hit_cells.size(); ++k) {
    EXPECT_TRUE(hit->lethal_at_next_plan[k]) << "hit cell (" << hit->hit_cells[k].ix << ", " << hit->hit_cells[k].iy
                                             << ") is not lethal in the cost map of the next plan";
  }
}

TEST_F(NavigatorInWorldTest, TheNextPlanAvoidsTheHitCells) {
  const FirstHit* hit = Hit();
  if (!hit) return;
  ASSERT_TRUE(hit->next_plan.has_value()) << "no plan after the hit: " << Drive().Summary();
  const planner::Path& path = *hit->next_plan;
  ASSERT_FALSE(path.empty()) << "the plan after the hit is empty; " << Drive().Summary();
  // Walk the path at 5 mm, as the planner benchmark checks lethal clipping.
  const planner::GridGeometry& geometry = Drive().map_geometry;
  int crossings = 0;
  Eigen::Vector2d first_crossing = Eigen::Vector2d::Zero();
  const double length_m = path.Length();
  for (double s_m = 0.0; s_m <= length_m; s_m += 0.005) {
    const Eigen::Vector2d p = path.PointAt(s_m);
    const auto cell = geometry.CellOf(p);
    if (!cell) continue;
    for (const planner::CellIndex& c : hit->hit_cells) {
      if (c == *cell) {
        if (crossings++ == 0) first_crossing = p;
      }
    }
  }
  EXPECT_EQ(crossings, 0) << "the next plan (" << path.points_W_m.size() << " points, " << length_m
                          << " m) passes through a hit cell at (" << first_crossing.x() << ", " << first_crossing.y()
                          << ")";
  // And it still leads to the goal.
  EXPECT_LE((path.points_W_m.back() - Drive().goal_W_m).norm(), 1.0) << Drive().Summary();
}

}  // namespace
}  // namespace lagr
