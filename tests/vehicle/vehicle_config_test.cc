// Decoding of vehicle/lagr.yaml's body, drive, sensors and pose_filter
// sections: the shipped file, every example in docs/vehicle.md, and bad input
// failing with file:line:col and the dotted key.
#include "vehicle/model/vehicle_config.h"

#include <regex>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "perception/pose/pose_filter.h"
#include "vehicle/interface/vehicle_file.h"
#include "vehicle/model/sensor_config.h"
#include "tools/drive/wheel_command_script.h"

namespace lagr::vehicle {
using perception::PoseFilterOptions;
using tools::WheelCommandScript;
namespace {

using ::testing::HasSubstr;

struct AllConfigs {
  VehicleConfig vehicle;
  SensorConfig sensors;
  PoseFilterOptions filter;
};

// Decodes a vehicle file's text as the loaders do (an unknown top-level
// section is an error).
AllConfigs Decode(const std::string& yaml, const std::string& file) {
  YamlMap root = VehicleFile().Parse(yaml, file);
  return AllConfigs{VehicleConfig::FromYaml(root), SensorConfig::FromYaml(root), PoseFilterOptions::FromYaml(root)};
}

// The fenced blocks of one language in a Markdown file.
std::vector<std::string> FencedBlocks(const std::string& path, const std::string& lang) {
  const std::string md = ReadFileToString(path);
  std::vector<std::string> out;
  const std::string open = "```" + lang + "\n";
  for (size_t pos = md.find(open); pos != std::string::npos; pos = md.find(open, pos)) {
    const size_t start = pos + open.size();
    const size_t end = md.find("```", start);
    out.push_back(md.substr(start, end - start));
    pos = end + 3;
  }
  return out;
}

TEST(VehicleConfigTest, ShippedFileHoldsTheDocumentedDefaults) {
  const std::string path = LAGR_SOURCE_DIR "/vehicle/lagr.yaml";
  const VehicleConfig v = VehicleConfig::LoadFile(path);
  const SensorConfig s = SensorConfig::LoadFile(path);
  const PoseFilterOptions f = PoseFilterOptions::LoadFile(path);
  const VehicleConfig dv;
  const SensorConfig ds;
  const PoseFilterOptions df;
  EXPECT_DOUBLE_EQ(v.body.mass_kg, 120.0);
  EXPECT_DOUBLE_EQ(v.body.length_m, dv.body.length_m);
  EXPECT_DOUBLE_EQ(v.drive.wheel_radius_m, 0.2);
  EXPECT_DOUBLE_EQ(v.drive.max_speed_mps, 1.3);
  EXPECT_DOUBLE_EQ(v.drive.max_torque_nm, dv.drive.max_torque_nm);
  EXPECT_DOUBLE_EQ(v.drive.wheelbase_m, dv.drive.wheelbase_m);
  EXPECT_DOUBLE_EQ(v.drive.motor_speed_gain, dv.drive.motor_speed_gain);
  EXPECT_DOUBLE_EQ(v.drive.lateral_friction_scale, dv.drive.lateral_friction_scale);
  EXPECT_DOUBLE_EQ(s.gps.rate_hz, ds.gps.rate_hz);
  EXPECT_DOUBLE_EQ(s.gps.white_sigma_m, ds.gps.white_sigma_m);
  EXPECT_DOUBLE_EQ(s.imu.gyro_sigma_radps, ds.imu.gyro_sigma_radps);
  EXPECT_EQ(s.encoders.ticks_per_rev, ds.encoders.ticks_per_rev);
  EXPECT_DOUBLE_EQ(s.ir.max_range_m, 1.0);
  EXPECT_DOUBLE_EQ(f.gyro_rate_sigma_radps, df.gyro_rate_sigma_radps);
  EXPECT_DOUBLE_EQ(f.initial_yaw_sigma_deg, df.initial_yaw_sigma_deg);
}

TEST(VehicleConfigTest, EveryYamlExampleInTheDocsLoads) {
  const std::string path = LAGR_SOURCE_DIR "/docs/vehicle.md";
  const std::vector<std::string> blocks = FencedBlocks(path, "yaml");
  ASSERT_EQ(blocks.size(), 3u) << "docs/vehicle.md should hold the body/drive, sensors and pose_filter examples";
  const AllConfigs a = Decode(blocks[0], "docs/vehicle.md#1");
  EXPECT_DOUBLE_EQ(a.vehicle.body.mass_kg, 140.0);
  EXPECT_EQ(a.vehicle.drive.wheels_per_side, 3);
  EXPECT_DOUBLE_EQ(a.vehicle.drive.lateral_friction_scale, 0.7);
  const AllConfigs b = Decode(blocks[1], "docs/vehicle.md#2");
  EXPECT_DOUBLE_EQ(b.sensors.gps.dropout_rate_per_s, 0.02);
  EXPECT_EQ(b.sensors.encoders.ticks_per_rev, 512);
  EXPECT_DOUBLE_EQ(b.sensors.motors.slip_min_speed_mps, 0.1);
  const AllConfigs c = Decode(blocks[2], "docs/vehicle.md#3");
  EXPECT_DOUBLE_EQ(c.filter.initial_yaw_sigma_deg, 5.0);
  EXPECT_DOUBLE_EQ(c.filter.gps_sigma_floor_m, 0.2);
}

TEST(VehicleConfigTest, TheDocsCommandCsvExampleParses) {
  const std::vector<std::string> blocks = FencedBlocks(LAGR_SOURCE_DIR "/docs/vehicle.md", "csv");
  ASSERT_EQ(blocks.size(), 1u);
  const WheelCommandScript s = WheelCommandScript::Parse(blocks[0], "docs/vehicle.md");
  ASSERT_EQ(s.rows().size(), 3u);
  EXPECT_DOUBLE_EQ(s.CommandAt(6.0).left_mps, -0.5);
  EXPECT_DOUBLE_EQ(s.end_time_s(), 8.0);
}

struct BadCase {
  const char* yaml;
  const char* message;  // expected substring, with file:line:col
  friend void PrintTo(const BadCase& c, std::ostream* os) { *os << "expects '" << c.message << "'"; }
};

class BadVehicleYamlTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadVehicleYamlTest, FailsNamingFileLineAndKey) {
  try {
    Decode(GetParam().yaml, "bad.yaml");
    FAIL() << "accepted:\n" << GetParam().yaml;
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadVehicleYamlTest,
    ::testing::Values(
        BadCase{"body:\n  mass_kg: 0\n", "bad.yaml:2:3: body.mass_kg: 0 is out of range"},
        BadCase{"body:\n  mas_kg: 100\n", "bad.yaml:2:3: body.mas_kg: unknown key"},
        BadCase{"drive:\n  wheel_radius_m: big\n", "bad.yaml:2:3: drive.wheel_radius_m: expected a number"},
        BadCase{"drive:\n  wheels_per_side: 7\n", "bad.yaml:2:3: drive.wheels_per_side: 7 is out of range"},
        BadCase{"drive:\n  track_width_m: 0.9\n", "bad.yaml: drive.track_width_m (0.9) must not exceed body.width_m"},
        BadCase{"body:\n  bumper_height_m: 0.1\n", "bad.yaml:1:1: body: bumper_height_m (0.1) must be in"},
        BadCase{"sensors:\n  gps:\n    rate_hz: 0.5\n", "bad.yaml:3:5: sensors.gps.rate_hz: 0.5 is out of range"},
        BadCase{"sensors:\n  gps:\n    white_sigma: 1\n", "bad.yaml:3:5: sensors.gps.white_sigma: unknown key"},
        BadCase{"sensors:\n  lidar: {}\n", "bad.yaml:2:3: sensors.lidar: unknown key"},
        BadCase{"sensors:\n  encoders:\n    ticks_per_rev: 10.5\n", "bad.yaml:3:5: sensors.encoders.ticks_per_rev: expected a whole number"},
        BadCase{"pose_filter:\n  gps_sigma_floor_m: -1\n", "bad.yaml:2:3: pose_filter.gps_sigma_floor_m: -1 is out of range"},
        BadCase{"wheels: 4\n", "bad.yaml:1:1: wheels: unknown key"},
        BadCase{"body: {}\npose_filtr:\n  accel_sigma_mps2: 1\n", "bad.yaml:2:1: pose_filtr: unknown key"}));

}  // namespace
}  // namespace lagr::vehicle
