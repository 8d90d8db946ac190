// `lagr generate`: the program writes the generator's bytes, `lagr check`
// accepts the file and finds its goal reachable, and a bad family or seed
// exits 2 with the message.
#include <gtest/gtest.h>

#include "tests/support/program_run.h"
#include "tools/generate/course_family.h"
#include "tools/generate/world_yaml.h"

namespace lagr::generate {
namespace {

using test_support::ProgramRun;
using test_support::RunLagr;

std::string Describe(const ProgramRun& r) { return "stdout:\n" + r.out + "stderr:\n" + r.err; }

TEST(GenerateCommandTest, WritesTheGeneratorsBytesAndCheckAcceptsThem) {
  const std::string dir = test_support::FreshDir("generate_command");
  const std::string file = dir + "/grass-1001.yaml";
  const ProgramRun gen = RunLagr("generate grass --seed 1001 --out '" + file + "'", dir + "/gen");
  ASSERT_EQ(gen.exit_status, 0) << Describe(gen);
  EXPECT_EQ(gen.out.rfind("wrote " + file + ": grass-1001 (held-out seed)\n", 0), 0u) << Describe(gen);
  EXPECT_EQ(test_support::ReadFileIfThere(file), WorldYaml(GenerateWorld("grass", 1001)));
  const ProgramRun check = RunLagr("check '" + file + "'", dir + "/check");
  ASSERT_EQ(check.exit_status, 0) << Describe(check);
  EXPECT_NE(check.out.find("world grass-1001 (" + file + "): OK"), std::string::npos) << Describe(check);
  EXPECT_NE(check.out.find("shortest true path"), std::string::npos) << Describe(check);
  EXPECT_EQ(check.out.find("WARNING"), std::string::npos) << Describe(check);
}

TEST(GenerateCommandTest, AnUnknownFamilyOrASeedPastTheLimitExitsTwo) {
  const std::string dir = test_support::FreshDir("generate_command_bad");
  const ProgramRun maze = RunLagr("generate maze --seed 1 --out '" + dir + "/x.yaml'", dir + "/maze");
  EXPECT_EQ(maze.exit_status, 2) << Describe(maze);
  EXPECT_EQ(maze.err, "lagr: no course family 'maze'; the families are: barrier, cul-de-sac, lane, grass, mixed\n");
  const ProgramRun far = RunLagr("generate lane --seed 2000000001 --out '" + dir + "/x.yaml'", dir + "/far");
  EXPECT_EQ(far.exit_status, 2) << Describe(far);
  EXPECT_EQ(far.err, "lagr: seed 2000000001 is past 2000000000\n");
  EXPECT_EQ(test_support::ReadFileIfThere(dir + "/x.yaml"), "") << "nothing written";
}

}  // namespace
}  // namespace lagr::generate
