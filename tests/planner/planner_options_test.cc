#include "planner/planner_options.h"

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/config_error.h"

namespace lagr::planner {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& yaml) {
  try {
    YamlMap root = YamlMap::LoadString(yaml, "p.yaml");
    YamlMap p = root.RequireMap("planner");
    PlannerOptions::FromYaml(p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerOptionsTest, PlannerYamlHoldsExactlyTheDefaults) {
  const PlannerOptions o = PlannerOptions::LoadFile(std::string(LAGR_SOURCE_DIR) + "/planner/planner.yaml");
  const PlannerOptions d;
  EXPECT_EQ(o.ompl.planner, d.ompl.planner);
  EXPECT_EQ(o.ompl.budget_iterations, d.ompl.budget_iterations);
  EXPECT_EQ(o.ompl.heuristic, d.ompl.heuristic);
  EXPECT_DOUBLE_EQ(o.ompl.corridor_fraction, d.ompl.corridor_fraction);
  EXPECT_DOUBLE_EQ(o.world_model.bumper_weight, d.world_model.bumper_weight);
  EXPECT_DOUBLE_EQ(o.world_model.max_weight, d.world_model.max_weight);
  EXPECT_DOUBLE_EQ(o.cost_map.lethal_inflation_m, d.cost_map.lethal_inflation_m);
  EXPECT_DOUBLE_EQ(o.cost_map.unknown_cost, d.cost_map.unknown_cost);
  EXPECT_DOUBLE_EQ(o.replanner.cycle_period_s, d.replanner.cycle_period_s);
  EXPECT_EQ(o.follower.max_speed_mps, d.follower.max_speed_mps);
  EXPECT_FALSE(o.follower.max_speed_mps.has_value()) << "the file leaves the top speed to the robot";
  EXPECT_DOUBLE_EQ(o.reflexes.hit_beyond_bumper_m, d.reflexes.hit_beyond_bumper_m);
  EXPECT_DOUBLE_EQ(o.reflexes.backup_distance_m, d.reflexes.backup_distance_m);
  EXPECT_DOUBLE_EQ(o.reflexes.stuck_time_s, d.reflexes.stuck_time_s);
  EXPECT_DOUBLE_EQ(o.navigator.goal_tolerance_m, d.navigator.goal_tolerance_m);
}

TEST(PlannerOptionsTest, EveryYamlExampleInTheDocsLoads) {
  std::ifstream in(std::string(LAGR_SOURCE_DIR) + "/docs/planner.md");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  // Every ```yaml fenced block (plain string search: std::regex trips GCC 12's
  // -Wmaybe-uninitialized under the sanitizers).
  int examples = 0;
  const std::string open = "```yaml\n", close = "```";
  for (size_t at = doc.find(open); at != std::string::npos; at = doc.find(open, at)) {
    const size_t body = at + open.size(), end = doc.find(close, body);
    ASSERT_NE(end, std::string::npos) << "unterminated yaml block";
    const std::string yaml = doc.substr(body, end - body);
    ++examples;
    YamlMap root = PlannerFile().Parse(yaml, "docs/planner.md example " + std::to_string(examples));
    YamlMap p = root.RequireMap("planner");
    EXPECT_NO_THROW(PlannerOptions::FromYaml(p)) << yaml;
    at = end + close.size();
  }
  EXPECT_GE(examples, 2);
}

TEST(PlannerOptionsTest, BadValuesNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("planner:\n  ompl:\n    planner: prm\n"),
            "p.yaml:3:5: planner.ompl.planner: 'prm' is not one of: rrtstar, informed_rrtstar, bitstar, abitstar, grid");
  EXPECT_THAT(ErrorOf("planner:\n  follower:\n    max_speed_mps: 0\n"),
              HasSubstr("p.yaml:3:5: planner.follower.max_speed_mps: 0 is out of range"));
  EXPECT_THAT(ErrorOf("planner:\n  reflexes:\n    backup_distanc_m: 1\n"),
              HasSubstr("p.yaml:3:5: planner.reflexes.backup_distanc_m: unknown key"));
  EXPECT_THAT(ErrorOf("planner:\n  reflexes:\n    ir_slow_m: 0.2\n    ir_stop_m: 0.5\n"),
              HasSubstr("p.yaml:2:3: planner.reflexes: ir_stop_m (0.5) must not exceed ir_slow_m (0.2)"));
}

// What moved to the robot's description is an error that says where it went.
TEST(PlannerOptionsTest, TheRobotsGeometryIsNoLongerAPlannerSetting) {
  EXPECT_EQ(ErrorOf("planner:\n  cost_map:\n    vehicle_length_m: 1.2\n"),
            "p.yaml:3:5: planner.cost_map.vehicle_length_m: no longer a setting: the footprint is the robot's: "
            "body.length_m of the vehicle file");
  EXPECT_THAT(ErrorOf("planner:\n  follower:\n    track_width_m: 0.6\n"),
              HasSubstr("p.yaml:3:5: planner.follower.track_width_m: no longer a setting: the wheel track is the "
                        "robot's: drive.track_width_m"));
  EXPECT_THAT(ErrorOf("planner:\n  reflexes:\n    hit_ahead_m: 0.7\n"),
              HasSubstr("p.yaml:3:5: planner.reflexes.hit_ahead_m: no longer a setting"));
  EXPECT_THAT(ErrorOf("planner:\n  world_model:\n    ir_lateral_m: 0.25\n"),
              HasSubstr("p.yaml:3:5: planner.world_model.ir_lateral_m: no longer a setting: the IR rays start at "
                        "the robot's IR mounts"));
}

// The top speed is the robot's: the follower may drive slower, never faster,
// and the backup stays within it.
TEST(PlannerOptionsTest, SpeedsFitTheRobot) {
  const RobotDescription robot;
  PlannerOptions o;
  EXPECT_NO_THROW(o.CheckFor(robot));
  o.follower.max_speed_mps = 1.0;
  EXPECT_NO_THROW(o.CheckFor(robot));
  o.follower.max_speed_mps = 2.0;
  try {
    o.CheckFor(robot);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "planner.follower: max_speed_mps (2) must not exceed the robot's top speed "
                           "(drive.max_speed_mps of the vehicle file: 1.3)");
  }
  o.follower.max_speed_mps = 0.1;
  EXPECT_THAT([&] {
    try {
      o.CheckFor(robot);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), HasSubstr("planner.follower: min_speed_mps (0.2) must not exceed the top speed (0.1)"));
  PlannerOptions backing;
  backing.reflexes.backup_speed_mps = 1.5;
  EXPECT_THROW(backing.CheckFor(robot), ConfigError);
  RobotDescription fast;
  fast.drive.max_speed_mps = 2.0;
  EXPECT_NO_THROW(backing.CheckFor(fast));
}

}  // namespace
}  // namespace lagr::planner
