// The vehicle file and the planner file as wholes: every loader of either
// rejects a misspelt top-level section with file:line:key (it used to be
// ignored silently, giving the defaults), and accepts the shipped files.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "perception/learner/perception_options.h"
#include "perception/pose/pose_filter.h"
#include "planner/planner_options.h"
#include "tests/tools/config_error_helpers.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/interface/vehicle_file.h"
#include "vehicle/model/camera_rig_config.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/vehicle_config.h"
#include "vehicle/onboard/onboard_stack.h"

namespace lagr {
namespace {

using ::testing::HasSubstr;

const std::string kVehicleYaml = LAGR_SOURCE_DIR "/vehicle/lagr.yaml";
const std::string kPlannerYaml = LAGR_SOURCE_DIR "/planner/planner.yaml";

// `text` in a temporary file `name`.
std::string TempFile(const std::string& name, const std::string& text) {
  const std::string dir = ::testing::TempDir() + "/config_files_test";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  WriteFileAtomically(path, text);
  return path;
}

// The shipped file with `lines` appended, in a temporary file.
std::string WithExtraLines(const std::string& shipped, const std::string& lines, const std::string& name) {
  return TempFile(name, ReadFileToString(shipped) + lines);
}

int LineCount(const std::string& path) {
  const std::string text = ReadFileToString(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ConfigFilesTest, TheShippedFilesLoadThroughEveryLoader) {
  EXPECT_NO_THROW(vehicle::VehicleConfig::LoadFile(kVehicleYaml));
  EXPECT_NO_THROW(vehicle::SensorConfig::LoadFile(kVehicleYaml));
  EXPECT_NO_THROW(vehicle::CameraRigConfig::LoadFile(kVehicleYaml));
  EXPECT_NO_THROW(perception::PoseFilterOptions::LoadFile(kVehicleYaml));
  EXPECT_NO_THROW(perception::LoadPerceptionOptions(kVehicleYaml));
  EXPECT_NO_THROW(RobotDescription::LoadFile(kVehicleYaml));
  EXPECT_NO_THROW(planner::PlannerOptions::LoadFile(kPlannerYaml));
  EXPECT_NO_THROW(onboard::OnboardConfig::Load(kVehicleYaml, kPlannerYaml));
}

TEST(ConfigFilesTest, AMisspeltVehicleSectionIsAnErrorForEveryLoader) {
  const std::string path = WithExtraLines(kVehicleYaml, "pose_filtr:\n  accel_sigma_mps2: 0.9\n", "lagr.yaml");
  const std::string expected =
      fmt::format("{}:{}:1: pose_filtr: unknown key (expected one of: ", path, LineCount(kVehicleYaml) + 1);
  const std::vector<std::pair<std::string, std::function<void()>>> loaders = {
      {"VehicleConfig", [&] { vehicle::VehicleConfig::LoadFile(path); }},
      {"SensorConfig", [&] { vehicle::SensorConfig::LoadFile(path); }},
      {"CameraRigConfig", [&] { vehicle::CameraRigConfig::LoadFile(path); }},
      {"PoseFilterOptions", [&] { perception::PoseFilterOptions::LoadFile(path); }},
      {"PerceptionOptions", [&] { perception::LoadPerceptionOptions(path); }},
      {"RobotDescription", [&] { RobotDescription::LoadFile(path); }},
      {"OnboardConfig", [&] { onboard::OnboardConfig::Load(path, kPlannerYaml); }},
  };
  for (const auto& [name, load] : loaders) EXPECT_THAT(ConfigErrorOf(load), HasSubstr(expected)) << name;
  // The message lists the sections the file may hold.
  std::string all;
  for (const FileSection& s : VehicleFile().sections()) all += (all.empty() ? "" : ", ") + s.name;
  EXPECT_THAT(ConfigErrorOf(loaders[0].second), HasSubstr("(expected one of: " + all + ")"));
}

TEST(ConfigFilesTest, AMisspeltPlannerSectionIsAnErrorForEveryLoader) {
  const std::string top = WithExtraLines(kPlannerYaml, "planer:\n  follower: {lookahead_m: 2.0}\n", "planner.yaml");
  const std::string expected =
      fmt::format("{}:{}:1: planer: unknown key (expected one of: planner)", top, LineCount(kPlannerYaml) + 1);
  EXPECT_EQ(ConfigErrorOf([&] { planner::PlannerOptions::LoadFile(top); }), expected);
  EXPECT_EQ(ConfigErrorOf([&] { onboard::OnboardConfig::Load(kVehicleYaml, top); }), expected);
  // Inside `planner:`, a misspelt section is the unknown key it is.
  const std::string inner = WithExtraLines(kPlannerYaml, "  folower:\n    lookahead_m: 2.0\n", "planner_inner.yaml");
  EXPECT_EQ(ConfigErrorOf([&] { planner::PlannerOptions::LoadFile(inner); }),
            fmt::format("{}:{}:3: planner.folower: unknown key", inner, LineCount(kPlannerYaml) + 1));
}

// The robot's geometry is one description: what the simulator builds the
// vehicle from and what the onboard software believes come from the same keys.
TEST(ConfigFilesTest, SimulatorAndOnboardSoftwareReadTheRobotFromTheSameKeys) {
  std::string text = ReadFileToString(kVehicleYaml);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"  length_m: 1.2 ", "  length_m: 1.3 "},
                                 {"  track_width_m: 0.6 ", "  track_width_m: 0.62 "},
                                 {"  wheelbase_m: 0.45 ", "  wheelbase_m: 0.5 "},
                                 {"  max_speed_mps: 1.3\n", "  max_speed_mps: 1.1\n"},
                                 {"    lateral_offset_m: 0.2\n", "    lateral_offset_m: 0.22\n"}}) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  }
  const std::string path = TempFile("lagr_robot.yaml", text);
  const vehicle::VehicleConfig sim = vehicle::VehicleConfig::LoadFile(path);
  const vehicle::SensorConfig sensors = vehicle::SensorConfig::LoadFile(path);
  const onboard::OnboardConfig onboard = onboard::OnboardConfig::Load(path, kPlannerYaml);
  EXPECT_DOUBLE_EQ(sim.body.length_m, 1.3);
  EXPECT_DOUBLE_EQ(onboard.robot.body.length_m, 1.3);
  EXPECT_DOUBLE_EQ(onboard.robot.body.front_x_m(), 0.65);
  EXPECT_DOUBLE_EQ(sim.drive.track_width_m, 0.62);
  EXPECT_DOUBLE_EQ(onboard.robot.drive.track_width_m, 0.62);
  EXPECT_DOUBLE_EQ(onboard.robot.drive.front_wheel_contact_x_m(), 0.25);
  EXPECT_DOUBLE_EQ(sim.drive.max_speed_mps, 1.1);
  EXPECT_DOUBLE_EQ(onboard.robot.drive.max_speed_mps, 1.1);
  EXPECT_DOUBLE_EQ(sensors.ir.lateral_offset_m, 0.22);
  EXPECT_DOUBLE_EQ(onboard.robot.ir.lateral_offset_m, 0.22);
  EXPECT_TRUE(onboard.robot.Ir(-1.0).position_V.isApprox(IrMountOf(sim.body, sensors.ir, -1.0).position_V));
}

// The onboard software believes the robot with the calibration section's
// errors; the simulator builds the true one.
TEST(ConfigFilesTest, CalibrationErrorsChangeTheBeliefOnly) {
  std::string text = ReadFileToString(kVehicleYaml);
  const std::string from = "  ir_lateral_offset_m: 0.0\n";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "  ir_lateral_offset_m: 0.05\n");
  const std::string path = TempFile("lagr_calibrated.yaml", text);
  const onboard::OnboardConfig believed = onboard::OnboardConfig::Load(path, kPlannerYaml);
  EXPECT_DOUBLE_EQ(vehicle::SensorConfig::LoadFile(path).ir.lateral_offset_m, 0.2);
  EXPECT_DOUBLE_EQ(believed.robot.ir.lateral_offset_m, 0.25);
  EXPECT_NEAR(believed.robot.Ir(1.0).position_V.y(), 0.25, 1e-12);
  // The shipped file: no error, the belief is the truth.
  const onboard::OnboardConfig exact = onboard::OnboardConfig::Load(kVehicleYaml, kPlannerYaml);
  EXPECT_DOUBLE_EQ(exact.robot.ir.lateral_offset_m, vehicle::SensorConfig::LoadFile(kVehicleYaml).ir.lateral_offset_m);
  EXPECT_DOUBLE_EQ(exact.robot.ir.outward_angle_deg,
                   vehicle::SensorConfig::LoadFile(kVehicleYaml).ir.outward_angle_deg);
  const std::string typo = WithExtraLines(kVehicleYaml, "  ir_angle_deg: 1.0\n", "lagr_calibration_typo.yaml");
  EXPECT_THAT(ConfigErrorOf([&] { onboard::OnboardConfig::Load(typo, kPlannerYaml); }),
              HasSubstr(fmt::format("{}:{}:3: calibration.ir_angle_deg: unknown key", typo,
                                    LineCount(kVehicleYaml) + 1)));
}

// The planner file's speeds are checked against the vehicle file's robot.
TEST(ConfigFilesTest, APlannerFasterThanTheRobotIsAnError) {
  std::string text = ReadFileToString(kPlannerYaml);
  const std::string at = "    lookahead_m: 1.2\n";
  ASSERT_NE(text.find(at), std::string::npos);
  text.insert(text.find(at) + at.size(), "    max_speed_mps: 2.0\n");
  const std::string fast = TempFile("planner_fast.yaml", text);
  EXPECT_NO_THROW(planner::PlannerOptions::LoadFile(fast));  // alone, 2 m/s is a speed
  EXPECT_EQ(ConfigErrorOf([&] { onboard::OnboardConfig::Load(kVehicleYaml, fast); }),
            fmt::format("{}: planner.follower: max_speed_mps (2) must not exceed the robot's top speed "
                        "(drive.max_speed_mps of the vehicle file: 1.3) (vehicle file {})",
                        fast, kVehicleYaml));
}

}  // namespace
}  // namespace lagr
