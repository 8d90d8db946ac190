// A physics failure ends the run cleanly: on worlds/quick.yaml, the real
// Bullet bodies' velocities are made NaN 3 s into run 1
// (CourseRunOptions::physics_fault_for_testing). Run 1 must end there with the
// failure recorded in results.json, run 2 must run on a fresh physics world and
// reach the goal, and the recorded log must replay both runs exactly.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/common/atomic_file.h"
#include "tools/course/course_runner.h"
#include "tools/replay/replay.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(PhysicsFailureTest, ANanInTheBulletWorldEndsTheRunAndTheCourseGoesOn) {
  const std::string dir = ::testing::TempDir() + "/physics_failure";
  fs::remove_all(dir);
  CourseRunOptions o;
  o.world = "quick";
  o.runs = 2;
  o.out_dir = dir;
  o.record = true;
  o.progress = false;
  o.write_report = false;
  o.physics_fault_for_testing = CourseRunOptions::PhysicsFault{1, 3.0};
  const CourseRunOutput out = RunCourse(o);
  ASSERT_EQ(out.results.runs.size(), 2u);

  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(dir + "/results.json"));
  const nlohmann::json& run1 = j["runs"][0];
  const nlohmann::json& run2 = j["runs"][1];
  std::printf("run 1: failure '%s' at %.4f s; run 2: reached %d in %.3f s, failure %s\n",
              run1["failure"].get<std::string>().c_str(), run1["time_s"].get<double>(),
              run2["reached_goal"].get<bool>() ? 1 : 0, run2["time_s"].get<double>(), run2["failure"].dump().c_str());
  ASSERT_TRUE(run1["failure"].is_string()) << run1.dump(2);
  EXPECT_THAT(run1["failure"].get<std::string>(), HasSubstr("a body's state became NaN or infinite"));
  EXPECT_FALSE(run1["reached_goal"].get<bool>());
  EXPECT_NEAR(run1["time_s"].get<double>(), 3.0, 0.01) << "the run ends at the step that diverged";
  EXPECT_TRUE(run2["failure"].is_null()) << run2.dump(2);
  EXPECT_TRUE(run2["reached_goal"].get<bool>()) << run2.dump(2);
  EXPECT_GT(run2["time_s"].get<double>(), 10.0);

  // The failed run is in the log like any other: the replay reproduces both.
  const ReplayReport replay = ReplayLog({dir + "/robot_log.db", dir + "/replay", "", ""});
  EXPECT_EQ(replay.runs, 2);
  EXPECT_TRUE(replay.identical()) << replay.digest << " vs " << replay.live_digest;
}

}  // namespace
}  // namespace lagr::tools
