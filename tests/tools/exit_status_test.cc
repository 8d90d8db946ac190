// The `lagr` program's exit statuses (README "The program"), by running it on
// inputs nobody wrote to pass: 2 and a message naming the file for bad input
// (a directory, an unreadable, empty or binary file, a duplicated key, a bad
// command line), 5 and a message naming the path for an output that cannot be
// written (a file, a folder, a robot log), never a crash.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/program_run.h"

namespace lagr::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using test_support::ProgramRun;
using test_support::RunLagr;
namespace fs = std::filesystem;

// Each case's folder, made empty.
std::string FreshDir(const std::string& name) { return test_support::FreshDir("exit_status_test/" + name); }

std::string Describe(const ProgramRun& r) { return "stdout:\n" + r.out + "stderr:\n" + r.err; }

void ExpectExit(const ProgramRun& r, int status, const std::string& err) {
  EXPECT_EQ(r.exit_status, status) << Describe(r);
  EXPECT_EQ(r.err, err) << Describe(r);
}

TEST(ExitStatusTest, AWorldThatIsNotAYamlFileExitsTwoNamingIt) {
  const std::string dir = FreshDir("world_inputs");
  ExpectExit(RunLagr("check '" + dir + "'", dir + "/run_dir"), 2, "lagr: " + dir + ": is a directory, not a YAML file\n");
  std::ofstream(dir + "/empty.yaml").flush();
  ExpectExit(RunLagr("check '" + dir + "/empty.yaml'", dir + "/run_empty"), 2,
             "lagr: " + dir + "/empty.yaml: the file is empty (expected a YAML mapping)\n");
  // A PNG given where a world is expected: its eighth byte is a control character.
  const std::string png = std::string(LAGR_SOURCE_DIR) + "/assets/heightmaps/rolling_hills.png";
  ExpectExit(RunLagr("check '" + png + "'", dir + "/run_png"), 2,
             "lagr: " + png + ":1:1: not a YAML text file: byte 0x89 is not UTF-8\n");
  ExpectExit(RunLagr("check '" + dir + "/none.yaml'", dir + "/run_none"), 2,
             "lagr: " + dir + "/none.yaml: cannot open file: No such file or directory\n");
  // Unreadable even for root: reading /proc/self/mem at offset 0 fails.
  ExpectExit(RunLagr("check /proc/self/mem", dir + "/run_mem"), 2, "lagr: /proc/self/mem: cannot read: Input/output error\n");
}

TEST(ExitStatusTest, AKeyGivenTwiceExitsTwoWithFileLineAndKey) {
  const std::string dir = FreshDir("duplicate_key");
  const std::string world = dir + "/dup.yaml";
  std::ofstream(world) << "terrain: {min: [-10, -10], max: [10, 10]}\ncourse: {start: [-5, 0], goal: [5, 0], goal: [6, 0]}\n";
  ExpectExit(RunLagr("check '" + world + "'", dir), 2,
             "lagr: " + world + ":2:40: course.goal: key given twice (first at line 2, column 26)\n");
}

TEST(ExitStatusTest, AVehicleOrPlannerFileThatIsNotYamlExitsTwoNamingIt) {
  const std::string dir = FreshDir("config_inputs");
  const std::string vehicle = dir + "/lagr.yaml";
  std::ofstream(vehicle) << "body: {mass_kg: 50}\nbody: {mass_kg: 60}\n";
  ExpectExit(RunLagr("course quick --runs 1 --quiet --no-report --out '" + dir + "/out1' --vehicle '" + vehicle + "'",
                     dir + "/run_vehicle"),
             2, "lagr: " + vehicle + ":2:1: body: key given twice (first at line 1, column 1)\n");
  ExpectExit(RunLagr("course quick --runs 1 --quiet --no-report --out '" + dir + "/out2' --planner '" + dir + "'",
                     dir + "/run_planner"),
             2, "lagr: " + dir + ": is a directory, not a YAML file\n");
}

TEST(ExitStatusTest, ALogOrMemoryFileThatIsNotOneExitsTwoNamingIt) {
  const std::string dir = FreshDir("log_inputs");
  ExpectExit(RunLagr("replay '" + dir + "' --out '" + dir + "/replay'", dir + "/run_dir"), 2,
             "lagr: " + dir + ": not a file\n");
  const std::string world = std::string(LAGR_SOURCE_DIR) + "/worlds/quick.yaml";
  ExpectExit(RunLagr("replay '" + world + "' --out '" + dir + "/replay'", dir + "/run_yaml"), 2,
             "lagr: " + world + ": not a lagr robot log\n");
  const std::string memory = dir + "/memory";
  fs::create_directories(memory);
  const ProgramRun r = RunLagr("course quick --runs 1 --quiet --no-report --out '" + dir + "/out' --memory '" + memory + "'",
                               dir + "/run_memory");
  ExpectExit(r, 2, "lagr: " + memory + ": cannot read memory file: " + memory + ": is a directory, not a file\n");
}

TEST(ExitStatusTest, AnOutputThatCannotBeWrittenExitsFiveNamingIt) {
  const std::string dir = FreshDir("outputs");
  const std::string blocker = dir + "/a_file";
  std::ofstream(blocker) << "x";
  ExpectExit(RunLagr("check worlds/flat.yaml --true-map '" + blocker + "/map.png'", dir + "/run_png"), 5,
             "lagr: " + blocker + ": cannot create directory: Not a directory\n");
  ExpectExit(RunLagr("course quick --runs 1 --quiet --no-report --out '" + blocker + "/out'", dir + "/run_out"), 5,
             "lagr: " + blocker + "/out: cannot create directory: Not a directory\n");
  // The log's partial file cannot be created: a folder is in its place.
  const std::string out = dir + "/course";
  fs::create_directories(out + "/robot_log.db.partial/x");
  const ProgramRun r = RunLagr("course quick --runs 1 --quiet --no-report --record --out '" + out + "'", dir + "/run_log");
  EXPECT_EQ(r.exit_status, 5) << Describe(r);
  EXPECT_THAT(r.err, StartsWith("lagr: " + out + "/robot_log.db.partial: ")) << Describe(r);
}

TEST(ExitStatusTest, ABadCommandLineExitsTwoAndHelpExitsZero) {
  const std::string dir = FreshDir("command_line");
  const ProgramRun bad = RunLagr("check --no-such-option", dir + "/bad");
  EXPECT_EQ(bad.exit_status, 2) << Describe(bad);
  EXPECT_THAT(bad.err, HasSubstr("--no-such-option")) << Describe(bad);
  const ProgramRun none = RunLagr("", dir + "/none");
  EXPECT_EQ(none.exit_status, 2) << Describe(none);
  const ProgramRun help = RunLagr("--help", dir + "/help");
  EXPECT_EQ(help.exit_status, 0) << Describe(help);
  EXPECT_THAT(help.out, HasSubstr("Exit status")) << "the statuses are in --help";
}

}  // namespace
}  // namespace lagr::tools
