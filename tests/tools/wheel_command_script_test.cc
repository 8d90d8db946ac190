// Command CSV parsing: held commands, and bad files failing with file, line
// and column.
#include "tools/drive/wheel_command_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

using ::testing::HasSubstr;

TEST(WheelCommandScriptTest, RowsHoldUntilTheNextRow) {
  const auto s = WheelCommandScript::Parse(
      "# a comment\nt_s,left_mps,right_mps\n0.5, 1.0, 1.0\n\n2.0,-0.5,0.5\r\n3,0,0\n", "c.csv");
  EXPECT_DOUBLE_EQ(s.CommandAt(0.2).left_mps, 0.0) << "before the first row the robot stands";
  EXPECT_DOUBLE_EQ(s.CommandAt(0.5).right_mps, 1.0);
  EXPECT_DOUBLE_EQ(s.CommandAt(1.99).left_mps, 1.0);
  EXPECT_DOUBLE_EQ(s.CommandAt(2.0).left_mps, -0.5);
  EXPECT_DOUBLE_EQ(s.CommandAt(2.5).t_s, 2.5);
  EXPECT_DOUBLE_EQ(s.end_time_s(), 3.0);
}

TEST(WheelCommandScriptTest, TheShippedFieldDriveParses) {
  const auto s = WheelCommandScript::LoadFile(LAGR_SOURCE_DIR "/assets/commands/field_drive.csv");
  EXPECT_NEAR(s.end_time_s(), 60.0, 10.0);
}

struct BadCsv {
  const char* text;
  const char* message;
  friend void PrintTo(const BadCsv& c, std::ostream* os) { *os << "expects '" << c.message << "'"; }
};
class BadCommandCsvTest : public ::testing::TestWithParam<BadCsv> {};

TEST_P(BadCommandCsvTest, FailsNamingFileLineAndColumn) {
  try {
    WheelCommandScript::Parse(GetParam().text, "cmd.csv");
    FAIL() << "accepted:\n" << GetParam().text;
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCommandCsvTest,
    ::testing::Values(
        BadCsv{"", "cmd.csv:1:1: header: the file is empty"},
        BadCsv{"time,left,right\n0,1,1\n", "cmd.csv:1:1: header: expected 't_s,left_mps,right_mps'"},
        BadCsv{"t_s,left_mps,right_mps\n", "no command rows"},
        BadCsv{"t_s,left_mps,right_mps\n0,fast,1\n", "cmd.csv:2:3: left_mps: 'fast' is not a finite number"},
        BadCsv{"t_s,left_mps,right_mps\n0,1,\n", "cmd.csv:2:5: right_mps: '' is not a finite number"},
        BadCsv{"t_s,left_mps,right_mps\n0,1,1,4\n", "cmd.csv:2:7: expected 3 fields"},
        BadCsv{"t_s,left_mps,right_mps\n0,1\n", "cmd.csv:2:4: expected 3 fields"},
        BadCsv{"t_s,left_mps,right_mps\n-1,1,1\n", "cmd.csv:2:1: t_s: -1 must be >= 0"},
        BadCsv{"t_s,left_mps,right_mps\n0,1,1\n2,1,1\n 2,0,0\n", "cmd.csv:4:2: t_s: 2 must be greater"},
        BadCsv{"t_s,left_mps,right_mps\n0,nan,1\n", "cmd.csv:2:3: left_mps: 'nan' is not a finite number"}));

TEST(WheelCommandScriptTest, MissingFileIsAConfigError) {
  EXPECT_THROW(WheelCommandScript::LoadFile("/nonexistent/cmd.csv"), ConfigError);
}

}  // namespace
}  // namespace lagr::tools
