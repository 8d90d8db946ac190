// The robot drives through sensor faults (docs/faults.md): one run of
// worlds/quick.yaml in learn mode, real Bullet, OSMesa, SGBM stereo and the
// learner, with a fault file; the robot must reach the goal, its pose estimate
// must stay within the documented bound of the truth, and results.json must
// list what was injected beside what the robot noticed.
#include <cstdio>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/common/atomic_file.h"
#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

// The bound docs/faults.md states for the faults below: the estimate's
// horizontal error at every control tick.
constexpr double kPoseErrorBound_m = 1.0;

nlohmann::json RunWithFaults(const std::string& name, const std::string& faults_yaml) {
  const std::string dir = ::testing::TempDir() + "/fault_course_" + name;
  const std::string file = ::testing::TempDir() + "/" + name + ".faults.yaml";
  WriteFileAtomically(file, std::string_view(faults_yaml));
  CourseRunOptions o;
  o.world = "quick";
  o.runs = 1;
  o.out_dir = dir;
  o.progress = false;
  o.write_report = false;
  o.faults_path = file;
  RunCourse(o);
  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(dir + "/results.json"));
  const nlohmann::json& run = j["runs"][0];
  std::printf("%s: reached %d in %.1f s, pose error max %.3f m rms %.3f m, yaw max %.2f deg\n  injected %s\n  noticed %s\n",
              name.c_str(), run["reached_goal"].get<bool>() ? 1 : 0, run["time_s"].get<double>(),
              run["pose_error"]["max_m"].get<double>(), run["pose_error"]["rms_m"].get<double>(),
              run["pose_error"]["max_yaw_deg"].get<double>(), run["faults_injected"].dump().c_str(),
              run["sensor_health"].dump().c_str());
  return j;
}

TEST(FaultCourseTest, ThirtySecondGpsOutage) {
  const nlohmann::json j = RunWithFaults("gps_outage", "faults:\n  - {kind: gps_outage, at_s: 5, duration_s: 30}\n");
  const nlohmann::json& run = j["runs"][0];
  EXPECT_TRUE(run["reached_goal"].get<bool>());
  EXPECT_LT(run["pose_error"]["max_m"].get<double>(), kPoseErrorBound_m);
  ASSERT_EQ(run["faults_injected"].size(), 1u);
  EXPECT_EQ(run["faults_injected"][0]["kind"], "gps_outage");
  EXPECT_DOUBLE_EQ(run["faults_injected"][0]["start_s"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(run["faults_injected"][0]["end_s"].get<double>(), 35.0);
  const nlohmann::json& h = run["sensor_health"];
  EXPECT_NEAR(h["longest_coast_s"].get<double>(), 30.0, 0.5) << "it coasted through the outage";
  EXPECT_NEAR(h["gps_fixes_invalid"].get<int>(), 150, 1) << "30 s of 5 Hz fixes";
  EXPECT_EQ(h["gps_fixes_rejected"].get<int>(), 0) << "the fixes after the outage agree with the coasted estimate";
}

TEST(FaultCourseTest, OneStereoPairLostForTwentySeconds) {
  const nlohmann::json j =
      RunWithFaults("pair_lost", "faults:\n  - {kind: pair_lost, at_s: 5, duration_s: 20, pair: 1}\n");
  const nlohmann::json& run = j["runs"][0];
  EXPECT_TRUE(run["reached_goal"].get<bool>());
  EXPECT_LT(run["pose_error"]["max_m"].get<double>(), kPoseErrorBound_m);
  EXPECT_EQ(run["sensor_health"]["pair_frames_missing"].get<int>(), 100) << "20 s of 5 Hz frames of one pair";
  EXPECT_EQ(run["sensor_health"]["camera_ticks_missing"].get<int>(), 0);
}

TEST(FaultCourseTest, TenPercentOfCameraFramesDropped) {
  const nlohmann::json j = RunWithFaults("camera_drop", "faults:\n  - {kind: camera_drop, probability: 0.1}\n");
  const nlohmann::json& run = j["runs"][0];
  EXPECT_TRUE(run["reached_goal"].get<bool>());
  EXPECT_LT(run["pose_error"]["max_m"].get<double>(), kPoseErrorBound_m);
  ASSERT_EQ(run["faults_injected"].size(), 1u);
  const int dropped = run["faults_injected"][0]["ticks"].get<int>();
  const int received = run["sensor_health"]["camera_ticks"].get<int>();
  const double fraction = static_cast<double>(dropped) / (dropped + received);
  EXPECT_NEAR(fraction, 0.1, 0.05) << dropped << " of " << dropped + received;
  // The robot infers the missing ticks from the gaps in the stamps (from the
  // second tick on, once it knows the period).
  EXPECT_NEAR(run["sensor_health"]["camera_ticks_missing"].get<int>(), dropped, 1);
}

TEST(FaultCourseTest, GpsJumpIsRejectedAndAStuckBumperDoesNotFreezeTheRobot) {
  const nlohmann::json j = RunWithFaults("jump_and_bumper",
                                         "faults:\n"
                                         "  - {kind: gps_jump, at_s: 8, duration_s: 6, offset_east_m: 4, offset_north_m: 3}\n"
                                         "  - {kind: bumper_stuck, at_s: 15, duration_s: 20}\n");
  const nlohmann::json& run = j["runs"][0];
  EXPECT_TRUE(run["reached_goal"].get<bool>());
  EXPECT_LT(run["pose_error"]["max_m"].get<double>(), kPoseErrorBound_m);
  const nlohmann::json& h = run["sensor_health"];
  EXPECT_NEAR(h["gps_fixes_rejected"].get<int>(), 30, 1) << "6 s of 5 Hz fixes 5 m off";
  EXPECT_EQ(h["gps_relocks"].get<int>(), 0);
  EXPECT_EQ(h["bumper_stuck_detections"].get<int>(), 1);
  EXPECT_GT(h["bumper_ignored_s"].get<double>(), 10.0);
}

}  // namespace
}  // namespace lagr::tools
