// The `lagr sweep` and `lagr sweep-cell` commands as a user runs them: a bad
// experiment file exits 2 naming file:line:col and the key; cells that all
// fail exit 4 with the course's message in stderr, the summary and the JUnit
// file; --slurm writes the job array and the cell list, and a task asking for
// a cell that is not there exits 2.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(SweepCommandTest, BadExperimentExitsTwoNamingFileLineAndKey) {
  const std::string dir = lagr::test_support::FreshDir("sweep_bad");
  std::ofstream(dir + "/bad.yaml") << "worlds: [quick]\nmodes: [learn]\nseeds: [1]\nruns: many\n";
  const auto r = lagr::test_support::RunCommand(lagr::test_support::LagrProgram() + " sweep " + dir + "/bad.yaml --out " + dir +
                                               "/out",
                                           dir);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_EQ(r.err, "lagr: " + dir + "/bad.yaml:4:1: runs: expected a number, got 'many'\n");
}

TEST(SweepCommandTest, AMisspeltModeExitsTwoBeforeAnyCellRuns) {
  const std::string dir = lagr::test_support::FreshDir("sweep_bad_mode");
  std::ofstream(dir + "/x.yaml") << "worlds: [quick]\nmodes: [learn, lern]\nseeds: [1]\n";
  const auto r = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + dir + "/x.yaml --out " + dir + "/out", dir);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(dir + "/x.yaml:2:16: modes[1]: no mode 'lern'; the modes are: geometry, memory, learn,"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << "nothing is written for a bad experiment";
}

// A world file that exists but does not decode fails in its cells (the
// course reads it), so the sweep records them as failed and goes on.
TEST(SweepCommandTest, FailedCellsExitFourAndTheSummaryNamesThem) {
  const std::string dir = lagr::test_support::FreshDir("sweep_failed_cells");
  std::ofstream(dir + "/broken.yaml") << "name: broken\nsize_m: big\n";
  std::ofstream(dir + "/x.yaml") << "worlds: [broken.yaml]\nmodes: [learn]\nseeds: [1, 2]\nruns: 1\n"
                                    "expect: [{world: broken, mode: learn, metric: reached_goal_rate, at_least: 1}]\n";
  const auto r = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + dir + "/x.yaml --out " + dir + "/out --jobs 2", dir);
  EXPECT_EQ(r.exit_status, 4) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("sweep: FAILED cells/broken/learn/seed-1: exit status 2: lagr: " + dir + "/broken.yaml:2:1: size_m: unknown key"));
  EXPECT_THAT(r.err, HasSubstr("sweep: 0/2 cells done (0 skipped), 2 failed, 0 left (0 running)"));
  EXPECT_THAT(r.out, HasSubstr("sweep x: 2 cells, 0 complete, 2 failed, 0 missing"));
  EXPECT_THAT(r.out, HasSubstr("ERROR: 2 cells not complete"));
  const std::string junit = ReadFileToString(dir + "/out/junit.xml");
  EXPECT_THAT(junit, HasSubstr("tests=\"1\" failures=\"0\" errors=\"1\""));
  const auto summary = nlohmann::json::parse(ReadFileToString(dir + "/out/summary.json"));
  EXPECT_EQ(summary["cell_results"][1]["state"], "failed");
  EXPECT_THAT(summary["cell_results"][1]["failure"].get<std::string>(), HasSubstr("exit status 2: "));
}

TEST(SweepCommandTest, SlurmWritesTheArrayAndCellList) {
  const std::string dir = lagr::test_support::FreshDir("sweep_slurm_files");
  const auto r = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep experiments/smoke.yaml --out " + dir + "/out --slurm --jobs 3", dir);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string script = ReadFileToString(dir + "/out/sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-3%3\n"));
  EXPECT_THAT(script, HasSubstr("sweep-cell '" + fs::absolute(dir + "/out").lexically_normal().string() + "'"));
  EXPECT_TRUE(fs::is_directory(dir + "/out/slurm"));
  const std::string tsv = ReadFileToString(dir + "/out/cells.tsv");
  EXPECT_THAT(tsv, HasSubstr("3\tquick\tgeometry\t2\tcells/quick/geometry/seed-2\tcourse\tquick\t--mode\tgeometry"));
  // A task asking for a cell that is not there.
  const auto c = lagr::test_support::RunCommand(lagr::test_support::LagrProgram() + " sweep-cell " + dir + "/out 4", dir);
  EXPECT_EQ(c.exit_status, 2);
  EXPECT_EQ(c.err, "lagr: " + dir + "/out/cells.tsv: no cell 4 (it lists 4)\n");
}

// Generated worlds are written into the sweep folder before anything runs (so
// a Slurm array's tasks find them), and the cells name those files.
TEST(SweepCommandTest, GeneratedWorldsAreWrittenIntoTheSweepFolder) {
  const std::string dir = lagr::test_support::FreshDir("sweep_generated_worlds");
  {
    std::ofstream(dir + "/gen.yaml") << "worlds: [{family: cul-de-sac, seeds: [1001, 1002]}]\nmodes: [learn]\n"
                                        "seeds: [1]\nruns: 1\n";
  }
  const auto r = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + dir + "/gen.yaml --out " + dir + "/out --slurm", dir);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string world = fs::absolute(dir + "/out/worlds/cul-de-sac-1002.yaml").lexically_normal().string();
  EXPECT_THAT(ReadFileToString(world), HasSubstr("# cul-de-sac-1002: generated by `lagr generate cul-de-sac --seed "
                                                 "1002` (a held-out seed)"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/out/worlds/cul-de-sac-1001.yaml"));
  const std::string tsv = ReadFileToString(dir + "/out/cells.tsv");
  EXPECT_THAT(tsv, HasSubstr("1\tcul-de-sac-1002\tlearn\t1\tcells/cul-de-sac-1002/learn/seed-1\tcourse\t"
                             "{sweep}/worlds/cul-de-sac-1002.yaml\t--mode\tlearn"));
}

// With --slurm, the cells that take their models from other cells are a
// second array, to submit after the first (nothing runs here).
TEST(SweepCommandTest, SlurmPutsCarriedCellsInASecondArray) {
  const std::string dir = lagr::test_support::FreshDir("sweep_carried_slurm");
  const std::string experiment = lagr::test_support::SourceDir() + "/tests/data/experiments/carried_quick_flat.yaml";
  const auto s = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + experiment + " --out " + dir + "/slurm_out --slurm", dir);
  ASSERT_EQ(s.exit_status, 0) << s.err;
  EXPECT_THAT(ReadFileToString(dir + "/slurm_out/sweep.sbatch"), HasSubstr("#SBATCH --array=0-1%16\n"));
  const std::string second = ReadFileToString(dir + "/slurm_out/sweep-carried.sbatch");
  EXPECT_THAT(second, HasSubstr("#SBATCH --array=2%16\n"));
  EXPECT_THAT(second, HasSubstr("# Submit:   sbatch --dependency=afterany:JOBID "));
  EXPECT_THAT(s.out, HasSubstr("submit: jid=$(sbatch --parsable " + dir + "/slurm_out/sweep.sbatch) && sbatch "
                               "--dependency=afterany:${jid%%;*} " + dir + "/slurm_out/sweep-carried.sbatch\n"));
}

// An experiment of task eval through the commands: a bad `eval:` value exits
// 2 naming lagr eval's own settings; --slurm writes the array and the lagr
// eval cells; a Slurm task (sweep-cell) runs one, here refused by lagr eval
// (a broken world), recorded as failed; --collect then exits 4.
TEST(SweepCommandTest, AnEvalExperimentRunsItsCellsAsLagrEval) {
  const std::string dir = lagr::test_support::FreshDir("sweep_eval_commands");
  std::ofstream(dir + "/broken.yaml") << "name: broken\nsize_m: big\n";
  std::ofstream(dir + "/bad.yaml") << "task: eval\nworlds: [quick]\nseeds: [1]\neval: {features: colour}\n";
  const auto bad = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + dir + "/bad.yaml --out " + dir + "/bad_out", dir);
  EXPECT_EQ(bad.exit_status, 2) << bad.err;
  EXPECT_THAT(bad.err, HasSubstr(dir + "/bad.yaml:4:8: eval.features: 'colour' is not one of: all, no-texture, "
                                       "no-color, only-color, all-multiscale, no-color-multiscale"));
  EXPECT_FALSE(fs::exists(dir + "/bad_out"));

  std::ofstream(dir + "/x.yaml") << "task: eval\nworlds: [broken.yaml, {family: grass, seeds: [1001]}]\nseeds: [2]\n"
                                    "eval: {points_per_frame: 5}\n";
  const auto s = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + dir + "/x.yaml --out " + dir + "/out --slurm", dir);
  ASSERT_EQ(s.exit_status, 0) << s.err;
  EXPECT_THAT(ReadFileToString(dir + "/out/sweep.sbatch"), HasSubstr("#SBATCH --array=0-1%16\n"));
  const std::string tsv = ReadFileToString(dir + "/out/cells.tsv");
  const std::string broken = fs::absolute(dir + "/broken.yaml").lexically_normal().string();
  EXPECT_THAT(tsv, HasSubstr("0\tbroken\teval\t2\tcells/broken/eval/seed-2\teval\t" + broken +
                             "\t--seed\t2\t--quiet\t--points-per-frame\t5\n"));
  EXPECT_THAT(tsv, HasSubstr("1\tgrass-1001\teval\t2\tcells/grass-1001/eval/seed-2\teval\t"
                             "{sweep}/worlds/grass-1001.yaml\t--seed\t2\t--quiet\t--points-per-frame\t5\n"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/out/worlds/grass-1001.yaml"));
  const auto c = lagr::test_support::RunCommand(lagr::test_support::LagrProgram() + " sweep-cell " + dir + "/out 0", dir);
  EXPECT_EQ(c.exit_status, 1) << c.err;
  const auto failed = nlohmann::json::parse(ReadFileToString(dir + "/out/cells/broken/eval/seed-2/failed.json"));
  EXPECT_EQ(failed["reason"], "exit status 2");
  EXPECT_EQ(failed["args"][0], "eval");
  EXPECT_THAT(failed["stderr_tail"].get<std::string>(), HasSubstr(broken + ":2:1: size_m: unknown key"));
  const auto collect = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + dir + "/x.yaml --out " + dir + "/out --collect", dir);
  EXPECT_EQ(collect.exit_status, 4) << collect.out << collect.err;
  EXPECT_THAT(collect.out, HasSubstr("sweep x: 2 cells, 0 complete, 1 failed, 1 missing"));
  const auto summary = nlohmann::json::parse(ReadFileToString(dir + "/out/summary.json"));
  EXPECT_EQ(summary["task"], "eval");
  EXPECT_EQ(summary["cell_results"][0]["state"], "failed");
  EXPECT_TRUE(summary["groups"][0]["metrics"]["percent_correct"].is_null());
}

}  // namespace
}  // namespace lagr::tools
