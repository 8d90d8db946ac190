// End-to-end tests of the `lagr` program: `lagr drive` on
// worlds/flat.yaml with a small command CSV writes DIR/trajectory.csv with a
// header naming units and one row per physics step that has a reading; a
// malformed CSV exits 2 naming the file and line; `lagr check` exits 2 with the
// file:line:col message on bad worlds and 0 on worlds/field.yaml. Each case
// runs the built binary (LAGR_BINARY_DIR/bin/lagr) in a child process.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/physics/physics_world.h"
#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"
#include "vehicle/model/sensor_config.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using test_support::ProgramRun;
using test_support::RunLagr;

std::string FreshDir(const std::string& name) { return test_support::FreshDir("drive_command_test/" + name); }

std::string WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Comma-separated fields, keeping empty ones (also a trailing one).
std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// The message a bad world file promises in its first line ("# expect: :L:C: ...").
std::string ExpectedMessage(const std::string& world_path) {
  const std::string first = Lines(ReadFileToString(world_path)).at(0);
  const std::string tag = "# expect: ";
  EXPECT_THAT(first, StartsWith(tag)) << world_path;
  return first.substr(std::min(first.size(), tag.size()));
}

TEST(DriveCommandTest, WritesATrajectoryWithUnitsAtThePhysicsRate) {
  const std::string dir = FreshDir("ok");
  // 2 s: straight at 0.5 m/s for 1 s, then a gentle left arc.
  const std::string csv = WriteText(dir + "/commands.csv", "t_s,left_mps,right_mps\n0.0,0.5,0.5\n1.0,0.4,0.6\n2.0,0,0\n");
  const ProgramRun r = RunLagr("drive worlds/flat.yaml --commands '" + csv + "' --out '" + dir + "'", dir);
  ASSERT_EQ(r.exit_status, 0) << "stdout:\n" << r.out << "stderr:\n" << r.err;
  ASSERT_TRUE(fs::exists(dir + "/trajectory.csv")) << r.out;

  const std::vector<std::string> lines = Lines(ReadFileToString(dir + "/trajectory.csv"));
  ASSERT_GE(lines.size(), 2u);
  const std::vector<std::string> header = Split(lines[0]);
  EXPECT_EQ(header.at(0), "t_s");
  for (const char* column : {"true_east_m", "est_east_m", "gps_east_m", "imu_gyro_z_radps", "cmd_left_mps"}) {
    EXPECT_THAT(header, ::testing::Contains(column)) << lines[0];
  }

  // A row on every physics step that has a reading: the fastest sensor, the
  // IMU, is due every second 1/240 s step, so rows come at its rate, each on
  // the physics clock.
  const double step_s = sim::PhysicsOptions{}.step_s;
  const vehicle::SensorConfig sensors = vehicle::SensorConfig::LoadFile(std::string(LAGR_SOURCE_DIR) + "/vehicle/lagr.yaml");
  const double row_period_s = 1.0 / sensors.imu.rate_hz;
  double previous_t_s = 0.0;
  int off_clock = 0, gaps = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> row = Split(lines[k]);
    ASSERT_EQ(row.size(), header.size()) << "row " << k << ": " << lines[k];
    const double t_s = std::stod(row[0]);
    const double steps = t_s / step_s;
    if (std::abs(steps - std::round(steps)) > 1e-3) ++off_clock;
    if (k > 1 && !(t_s - previous_t_s > 0.5 * step_s && t_s - previous_t_s < row_period_s + 0.5 * step_s)) ++gaps;
    previous_t_s = t_s;
  }
  EXPECT_EQ(off_clock, 0) << "rows whose t_s is not a multiple of the " << step_s << " s physics step";
  EXPECT_EQ(gaps, 0) << "rows more than " << row_period_s << " s apart (or not increasing)";
  const double rows = static_cast<double>(lines.size() - 1);
  EXPECT_NEAR(rows, 2.0 / row_period_s, 2.0) << "rows over 2 s; last t_s " << previous_t_s;
  EXPECT_NEAR(previous_t_s, 2.0, row_period_s + 1e-9);
  EXPECT_THAT(r.out, HasSubstr("trajectory.csv"));
}

TEST(DriveCommandTest, AMalformedCommandFileExitsTwoNamingFileAndLine) {
  const std::string dir = FreshDir("bad_csv");
  const std::string csv =
      WriteText(dir + "/bad_commands.csv", "t_s,left_mps,right_mps\n0.0,0.5,0.5\n1.0,fast,0.5\n");
  const ProgramRun r = RunLagr("drive worlds/flat.yaml --commands '" + csv + "' --out '" + dir + "'", dir);
  EXPECT_EQ(r.exit_status, 2) << "stdout:\n" << r.out << "stderr:\n" << r.err;
  // Line 3, column 5 ("1.0,fast,0.5"), the column's name and the bad value.
  EXPECT_THAT(r.err, HasSubstr("bad_commands.csv:3:5: left_mps: 'fast'"));
  EXPECT_FALSE(fs::exists(dir + "/trajectory.csv")) << "nothing should be written on bad input";
}

TEST(CheckCommandTest, BadWorldsExitTwoWithFileLineMessage) {
  for (const char* name : {"unknown_key", "wrong_type", "goal_in_tree"}) {
    const std::string path = std::string(LAGR_SOURCE_DIR) + "/tests/data/bad_worlds/" + name + ".yaml";
    const ProgramRun r = RunLagr("check '" + path + "'", FreshDir(std::string("check_") + name));
    EXPECT_EQ(r.exit_status, 2) << name << ": stdout:\n" << r.out << "stderr:\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::string(name) + ".yaml" + ExpectedMessage(path))) << name;
  }
}

TEST(CheckCommandTest, TheFieldWorldChecksOk) {
  const ProgramRun r = RunLagr("check worlds/field.yaml", FreshDir("check_field"));
  EXPECT_EQ(r.exit_status, 0) << "stdout:\n" << r.out << "stderr:\n" << r.err;
  EXPECT_THAT(r.out, HasSubstr("OK"));
  EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace lagr::tools
