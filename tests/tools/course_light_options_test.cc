// `lagr course --shadows on|off` and `--exposure fixed|auto` on a course of a
// few simulated seconds: a fence with the sun behind it, so its shadow lies on
// the ground the cameras see. The flags override the world's lighting schedule
// and the vehicle file; results.json records what was in force; shadows and
// auto exposure change what the robot sees (its output digest), and the same
// flags give the same digest. A recorded log names the exposure in force.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"
#include "tools/log/robot_log.h"

namespace lagr::tools {
namespace {

// The world's schedule entry says shadows; the course's own light does not.
constexpr const char* kWorld = R"(name: fence_shadow
description: A fence across the way, the sun behind it, so its shadow lies toward the robot; four seconds a run.
terrain: {min: [-15, -10], max: [15, 10], resolution_m: 0.2, base_material: field_grass}
obstacles:
  - {kind: fence, name: barrier, from: [0, -4], to: [0, 4], height_m: 0.7}
course:
  start: [-6, 0]
  goal: [8, 0]
  time_limit_s: 4
  sun_azimuth_deg: 0
  sun_elevation_deg: 30
  lighting:
    - {shadows: true}
  seed: 3
)";

struct Course {
  nlohmann::json results;  // results.json
  std::string said;        // what the program printed, for failures
  std::string out_dir;
};

// `lagr course WORLD --runs 1 FLAGS` into a folder of its own.
Course RunWith(const std::string& name, const std::string& flags) {
  const std::string dir = test_support::FreshDir("course_light_options/" + name);
  std::ofstream(dir + "/fence_shadow.yaml") << kWorld;
  const test_support::ProgramRun r = test_support::RunLagr(
      "course '" + dir + "/fence_shadow.yaml' --runs 1 --quiet --no-report --out '" + dir + "/out' " + flags, dir);
  Course c;
  c.out_dir = dir + "/out";
  c.said = "exit status " + std::to_string(r.exit_status) + "\nstdout:\n" + r.out + "stderr:\n" + r.err;
  EXPECT_EQ(r.exit_status, 0) << c.said;
  if (r.exit_status == 0) c.results = nlohmann::json::parse(ReadFileToString(dir + "/out/results.json"));
  return c;
}

bool ShadowsOf(const Course& c) { return c.results.at("runs").at(0).at("lighting").at("shadows").get<bool>(); }
std::string DigestOf(const Course& c) { return c.results.at("runs").at(0).at("output_digest").get<std::string>(); }

TEST(CourseLightOptionsTest, ShadowsAndExposureOverrideTheFilesAndChangeWhatTheRobotSees) {
  const Course off = RunWith("off", "--shadows off");
  const Course on = RunWith("on", "--shadows on");
  const Course on_again = RunWith("on_again", "--shadows on");
  const Course exposed = RunWith("auto", "--shadows off --exposure auto --record");
  ASSERT_FALSE(off.results.is_null() || on.results.is_null() || on_again.results.is_null() || exposed.results.is_null());

  EXPECT_FALSE(ShadowsOf(off)) << "--shadows off overrides the world's schedule entry\n" << off.said;
  EXPECT_TRUE(ShadowsOf(on)) << on.said;
  EXPECT_EQ(off.results.at("camera_exposure"), "fixed") << "the vehicle file's";
  EXPECT_EQ(exposed.results.at("camera_exposure"), "auto");
  EXPECT_EQ(RobotLogReader(exposed.out_dir + "/robot_log.db").RequireMetadata("camera_exposure"), "auto")
      << "the log records the exposure in force, not the vehicle file's";
  EXPECT_FALSE(ShadowsOf(exposed));

  EXPECT_NE(DigestOf(on), DigestOf(off)) << "the fence's shadow in view changes the robot's output";
  EXPECT_EQ(DigestOf(on_again), DigestOf(on)) << "the same flags, the same course";
  EXPECT_NE(DigestOf(exposed), DigestOf(off)) << "auto exposure changes the images";
}

// A value the option does not take: a bad command line, exit 2 naming the option and its values.
void ExpectRefused(const std::string& flags, const std::string& said) {
  const std::string dir = test_support::FreshDir("course_light_options/refused");
  const test_support::ProgramRun r = test_support::RunLagr("course quick --runs 1 --quiet " + flags, dir);
  EXPECT_EQ(r.exit_status, 2) << r.out << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr(said)) << r.err;
}

TEST(CourseLightOptionsTest, ShadowsTakeOnOrOff) { ExpectRefused("--shadows yes", "--shadows: yes not in {on,off}"); }
TEST(CourseLightOptionsTest, ExposureTakesTheCamerasModes) {
  ExpectRefused("--exposure manual", "--exposure: manual not in {fixed,auto}");
}

}  // namespace
}  // namespace lagr::tools
