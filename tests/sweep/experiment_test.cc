// Experiment files: a full file decodes to the cells' `lagr course` flags;
// every kind of bad input is a ConfigError naming file:line:col and the key.
#include "tools/sweep/experiment.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/program_run.h"
#include "tests/sweep/experiment_file_helpers.h"
#include "tools/common/config_error.h"
#include "tools/generate/course_family.h"
#include "tools/generate/world_yaml.h"
#include "tools/sweep/sweep_cell.h"

namespace lagr::tools {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  return WriteTestFile(dir, name, text);
}

std::string ErrorOf(const std::string& text) { return ExperimentErrorOf(text); }

TEST(ExperimentTest, DecodesWorldsModesSeedsAndCourseOptions) {
  const std::string dir = lagr::test_support::FreshDir("experiment_full");
  Write(dir, "planner.yaml", "# a planner file\n");
  Write(dir, "gps.yaml", "faults: [{kind: gps_outage, at_s: 5, duration_s: 10}]\n");
  std::filesystem::copy_file(lagr::test_support::SourceDir() + "/worlds/flat.yaml", dir + "/my-world.yaml");
  const std::string path = Write(dir, "exp.yaml", R"(
name: full
worlds: [quick, my-world.yaml]
seeds: {from: 3, to: 5}
runs: 2
timeout_s: 120
modes:
  - learn
  - {name: geometry, seeds: [9, 1]}
course_options: {report: false, no_stereo: [2], planner: planner.yaml, faults: gps.yaml, stereo: ideal, render_threads: 2,
                 trace: true}
expect:
  - {world: quick, mode: learn, metric: run2_over_run1, at_most: 0.9, on: ci_upper}
  - {world: all, mode: learn, metric: time_ratio, baseline: geometry, run: 1, at_most: 1.5}
)");
  const Experiment x = LoadExperiment(path);
  EXPECT_EQ(x.name, "full");
  ASSERT_EQ(x.worlds.size(), 2u);
  EXPECT_EQ(x.worlds[0].name, "quick");
  EXPECT_EQ(x.worlds[0].argument, "quick");
  EXPECT_EQ(x.worlds[1].name, "my-world");
  EXPECT_EQ(x.worlds[1].argument, std::filesystem::absolute(dir + "/my-world.yaml").lexically_normal().string());
  ASSERT_EQ(x.modes.size(), 2u);
  EXPECT_THAT(x.modes[0].seeds, ElementsAre(3, 4, 5));
  EXPECT_THAT(x.modes[1].seeds, ElementsAre(9, 1));
  EXPECT_EQ(x.runs, 2);
  EXPECT_DOUBLE_EQ(x.timeout_s, 120.0);
  // A fixed order, whatever the file's.
  const std::string planner = std::filesystem::absolute(dir + "/planner.yaml").lexically_normal().string();
  const std::string faults = std::filesystem::absolute(dir + "/gps.yaml").lexically_normal().string();
  EXPECT_THAT(x.course_flags, ElementsAre("--stereo", "ideal", "--no-stereo", "2", "--render-threads", "2",
                                          "--planner", planner, "--faults", faults, "--trace", "--no-report"));
  ASSERT_EQ(x.expectations.size(), 2u);
  EXPECT_EQ(x.expectations[0].run, 2);
  EXPECT_EQ(x.expectations[0].on, "ci_upper");
  EXPECT_EQ(x.expectations[0].Describe(), "quick/learn: run2_over_run1 (ci_upper) <= 0.9");
  EXPECT_EQ(x.expectations[1].on, "iqm");  // the default for ratios
  EXPECT_EQ(x.expectations[1].Describe(), "all/learn: time_ratio run 1 vs geometry (iqm) <= 1.5");
  EXPECT_THAT(x.expectations[1].location, StartsWith(path + ":14:5"));
}

TEST(ExperimentTest, ModeStringsAreNotCheckedHere) {
  // The course validates modes (and its component presets); the sweep passes any plain name through.
  EXPECT_EQ(ErrorOf("worlds: [quick]\nmodes: [learn-no-far, some-future-preset]\nseeds: [1]\n"), "");
}

// One bad file and the start of its error message (all of it unless `prefix`).
struct BadFile {
  std::string yaml;
  std::string error;
  bool prefix = false;
};

void ExpectErrors(const std::vector<BadFile>& cases) {
  for (const BadFile& c : cases) {
    const std::string error = ErrorOf(c.yaml);
    EXPECT_EQ(c.prefix ? error.substr(0, c.error.size()) : error, c.error) << c.yaml;
  }
}

// `{family: F, seeds: S}` names generated worlds: one a seed, FAMILY-SEED,
// written into the sweep folder's worlds/ with the generator's bytes.
TEST(ExperimentTest, GeneratedWorldsAreNamedFamilyAndSeedAndWrittenIntoTheSweepFolder) {
  const std::string dir = lagr::test_support::FreshDir("experiment_generated");
  const std::string path = Write(dir, "exp.yaml",
                                 "worlds: [quick, {family: barrier, seeds: {from: 1001, to: 1003}}, {family: lane, "
                                 "seeds: [1500]}]\nmodes: [learn]\nseeds: [1, 2]\n");
  Experiment x = LoadExperiment(path);
  ASSERT_EQ(x.worlds.size(), 5u);
  EXPECT_FALSE(x.worlds[0].generated());
  EXPECT_EQ(x.worlds[1].name, "barrier-1001");
  EXPECT_EQ(x.worlds[3].name, "barrier-1003");
  EXPECT_EQ(x.worlds[3].generator_seed, 1003u);
  EXPECT_EQ(x.worlds[4].name, "lane-1500");
  EXPECT_EQ(x.worlds[4].family, "lane");
  // The cells name the file in the sweep folder by placeholder, so a kept
  // cell resumes in another folder.
  EXPECT_EQ(x.worlds[1].argument, "{sweep}/worlds/barrier-1001.yaml");
  EXPECT_EQ(x.worlds[0].argument, "quick");

  const std::string sweep = dir + "/sweep";
  const std::string file = sweep + "/worlds/barrier-1001.yaml";
  EXPECT_FALSE(std::filesystem::exists(file)) << "loading writes nothing";
  WriteGeneratedWorlds(x, sweep);
  std::ifstream in(file);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, generate::WorldYaml(generate::GenerateWorld("barrier", 1001)));
  EXPECT_TRUE(std::filesystem::is_regular_file(sweep + "/worlds/lane-1500.yaml"));
  // The cells run `lagr course` on that file: 5 worlds x 1 mode x 2 seeds.
  const std::vector<SweepCell> cells = ExpandCells(x);
  ASSERT_EQ(cells.size(), 10u);
  EXPECT_EQ(cells[2].course_args.at(1), "{sweep}/worlds/barrier-1001.yaml");
  const std::string sweep_abs = std::filesystem::absolute(sweep).lexically_normal().string();
  EXPECT_EQ(LaunchArguments(cells[2], sweep, sweep + "/tmp").at(1), sweep_abs + "/worlds/barrier-1001.yaml");
  EXPECT_EQ(cells[2].world, "barrier-1001");
}

TEST(ExperimentTest, BadGeneratedWorldsNameFileLineAndKey) {
  ExpectErrors({
      {"worlds: [{family: maze, seeds: [1]}]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:11: worlds[0].family: no course family 'maze'; the families are: barrier, cul-de-sac, lane, grass, "
       "mixed"},
      {"worlds: [{family: barrier}]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:10: worlds[0]: missing required key 'seeds' (the generator's seeds: [1001, 1002] or {from: 1001, "
       "to: 1008})"},
      {"worlds: [{family: barrier, seed: 3}]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:28: worlds[0].seed: unknown key (expected one of: family, seeds)"},
      {"worlds: [{family: grass, seeds: {from: 9, to: 3}}]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:43: worlds[0].seeds.to: 3 is below from (9)"},
      {"worlds: [{family: grass, seeds: [2000000001]}]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:34: worlds[0].seeds[0]: expected a whole number, got '2000000001'"},
      {"worlds: [{family: grass, seeds: [4, 5]}, {family: grass, seeds: [5]}]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:42: worlds[1]: a second world named 'grass-5'"},
  });
}

TEST(ExperimentTest, BadInputNamesFileLineAndKey) {
  ExpectErrors({
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1]\nrunz: 3\n",
       "x.yaml:4:1: runz: unknown key (expected one of: name, description, task, worlds, modes, seeds, runs, "
       "timeout_s, course_options, eval, expect)"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: {from: 5, to: 2}\n",
       "x.yaml:3:18: seeds.to: 2 is below from (5)"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1, 2, 1]\n",
       "x.yaml:3:1: seeds: seed 1 appears twice"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1, -2]\n",
       "x.yaml:3:12: seeds[1]: -2 is out of range: must be at least 0"},
      {"worlds: [nowhere]\nmodes: [learn]\nseeds: [1]\n",
       "x.yaml:1:10: worlds[0]: no world 'nowhere'", true},
      {"worlds: [quick]\nmodes: [learn, learn]\nseeds: [1]\n",
       "x.yaml:2:16: modes[1]: mode 'learn' appears twice"},
      {"worlds: [quick]\nmodes: [learn]\n",
       "x.yaml:2:9: modes[0]: no seeds: give the experiment 'seeds', or this mode {name: ..., seeds: ...}"},
      {"worlds: [quick]\nmodes: [\"a b\"]\nseeds: [1]\n",
       "x.yaml:2:9: modes[0]: 'a b' cannot name a folder (letters, digits, . _ -)"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1]\ncourse_options: {stereo: fast}\n",
       "x.yaml:4:18: course_options.stereo: 'fast' is not one of: sgbm, ideal"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1]\nruns: 2\ncourse_options: {no_stereo: [3]}\n",
       "x.yaml:5:30: course_options.no_stereo[0]: 3 is out of range: must be [1, 2]"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1]\ncourse_options: {seed: 3}\n",
       "x.yaml:4:18: course_options.seed: unknown key (expected one of: stereo, no_stereo, render_threads, "
       "vehicle, planner, faults, trace, record, snapshots, report, shadows, exposure, lighting)"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1]\nruns: 0\n",
       "x.yaml:4:1: runs: 0 is out of range: must be [1, 20]"},
  });
}

TEST(ExperimentTest, BadExpectationsNameTheItem) {
  const std::string head = "worlds: [quick]\nmodes: [learn, geometry]\nseeds: [1]\nruns: 3\nexpect:\n";
  ExpectErrors({
      {head + "  - {world: quick, mode: learn, metric: speed, at_most: 1}\n",
       "x.yaml:6:33: expect[0].metric: 'speed' is not one of: reached_goal_rate, time_s, runK_over_run1 "
       "(K = 2..3), time_ratio, probability_of_improvement"},
      {head + "  - {world: quick, mode: learn, metric: run4_over_run1, at_most: 1}\n",
       "x.yaml:6:33: expect[0].metric: run 4 is not in 2..3 (runs)"},
      {head + "  - {world: quick, mode: learn, metric: time_ratio, at_most: 1}\n",
       "x.yaml:6:5: expect[0]: missing required key 'baseline'"},
      {head + "  - {world: quick, mode: learn, metric: time_ratio, baseline: learn, at_most: 1}\n",
       "x.yaml:6:53: expect[0].baseline: must be another mode than 'mode'"},
      {head + "  - {world: quick, mode: learn, metric: time_s, at_most: 1, on: value}\n",
       "x.yaml:6:61: expect[0].on: 'value' is not one of: iqm, median, ci_lower, ci_upper"},
      {head + "  - {world: quick, mode: learn, metric: time_s}\n",
       "x.yaml:6:5: expect[0]: needs at_most or at_least (or both)"},
      {head + "  - {world: all, mode: learn, metric: time_s, at_most: 1}\n",
       "x.yaml:6:6: expect[0].world: time_s is taken per world (times of different worlds do not pool)"},
      {head + "  - {world: lane, mode: learn, metric: time_s, at_most: 1}\n",
       "x.yaml:6:6: expect[0].world: 'lane' is not a world of this experiment, nor 'all'"},
      {head + "  - {world: quick, mode: oracle, metric: time_s, at_most: 1}\n",
       "x.yaml:6:20: expect[0].mode: 'oracle' is not a mode of this experiment"},
      {head + "  - {world: quick, mode: learn, metric: time_s, run: 4, at_most: 1}\n",
       "x.yaml:6:49: expect[0].run: 4 is out of range: must be [1, 3]"},
  });
}

// A mode may name the preset it runs and another cell's models to start from.
TEST(ExperimentTest, AModeTakesItsModelsFromAnotherModesCell) {
  const std::string dir = lagr::test_support::FreshDir("experiment_models_from");
  const std::string path = Write(dir, "exp.yaml",
                                 "worlds: [quick, flat]\nseeds: [1, 2]\nmodes:\n  - learn\n"
                                 "  - {name: learn-carried, preset: learn, seeds: [2], models_from: {world: quick, mode: learn}}\n");
  const Experiment x = LoadExperiment(path, {"learn", "geometry"});
  ASSERT_EQ(x.modes.size(), 2u);
  EXPECT_EQ(x.modes[0].course_mode(), "learn");
  EXPECT_FALSE(x.modes[0].models_from.has_value());
  EXPECT_EQ(x.modes[1].name, "learn-carried");
  EXPECT_EQ(x.modes[1].course_mode(), "learn");
  ASSERT_TRUE(x.modes[1].models_from.has_value());
  EXPECT_EQ(x.modes[1].models_from->world, "quick");
  EXPECT_EQ(x.modes[1].models_from->mode, "learn");
  EXPECT_THAT(x.modes[1].seeds, ElementsAre(2));
}

TEST(ExperimentTest, BadModelsSourcesNameTheItem) {
  const std::string head = "worlds: [quick, flat]\nseeds: [1]\nmodes:\n  - learn\n";
  ExpectErrors({
      {head + "  - {name: c, preset: learn, models_from: {world: field, mode: learn}}\n",
       "x.yaml:5:44: modes[1].models_from.world: 'field' is not a world of this experiment"},
      {head + "  - {name: c, preset: learn, models_from: {world: quick, mode: geometry}}\n",
       "x.yaml:5:58: modes[1].models_from.mode: 'geometry' is not a mode of this experiment"},
      {head + "  - {name: c, preset: learn, models_from: {world: quick, mode: c}}\n",
       "x.yaml:5:58: modes[1].models_from.mode: a mode cannot take its models from itself"},
      {head + "  - {name: c, preset: learn, models_from: {world: quick, mode: learn}}\n"
              "  - {name: d, preset: learn, models_from: {world: quick, mode: c}}\n",
       "x.yaml:6:58: modes[2].models_from.mode: 'c' takes its own models from another mode; name a mode that "
       "learns from scratch"},
      {head + "  - {name: c, preset: learn, seeds: [1, 3], models_from: {world: quick, mode: learn}}\n",
       "x.yaml:5:73: modes[1].models_from.mode: 'learn' has no seed 3 (a cell takes the models of the source cell "
       "at its own seed)"},
      {head + "  - {name: c, preset: learn, models_from: {world: quick, mode: learn, run: 2}}\n",
       "x.yaml:5:71: modes[1].models_from.run: unknown key (expected one of: world, mode)"},
      {head + "  - {name: c, models_from: {wrld: quick}}\n",
       "x.yaml:5:29: modes[1].models_from.wrld: unknown key (expected one of: world, mode)"},
  });
}

// A mode may run its preset with its own planner or vehicle file (beside the
// experiment file), given after course_options' flags; never both for one file.
TEST(ExperimentTest, AModeRunsItsPresetWithItsOwnPlannerFile) {
  const std::string dir = lagr::test_support::FreshDir("experiment_mode_planner");
  Write(dir, "tuned.yaml", "planner: {}\n");
  const std::string path = Write(dir, "exp.yaml",
                                 "worlds: [quick]\nseeds: [1]\ncourse_options: {trace: true}\nmodes:\n  - learn\n"
                                 "  - {name: learn-tuned, preset: learn, planner: tuned.yaml}\n");
  const Experiment x = LoadExperiment(path, {"learn"});
  ASSERT_EQ(x.modes.size(), 2u);
  EXPECT_FALSE(x.modes[0].varies_preset());
  EXPECT_TRUE(x.modes[1].varies_preset());
  const std::string tuned = (std::filesystem::path(dir) / "tuned.yaml").lexically_normal().string();
  EXPECT_THAT(x.modes[1].course_flags, ElementsAre("--planner", tuned));
  const std::vector<SweepCell> cells = ExpandCells(x);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_THAT(cells[0].course_args, ::testing::Not(::testing::Contains("--planner")));
  const std::vector<std::string>& args = cells[1].course_args;
  ASSERT_GE(args.size(), 3u);
  EXPECT_THAT(std::vector<std::string>(args.end() - 3, args.end()), ElementsAre("--trace", "--planner", tuned));
}

TEST(ExperimentTest, AModesPlannerFileMayNotAlsoBeACourseOption) {
  const std::string planner = lagr::test_support::SourceDir() + "/planner/planner.yaml";
  ExpectErrors({
      {"worlds: [quick]\nseeds: [1]\ncourse_options: {planner: " + planner + "}\nmodes:\n"
       "  - {name: t, preset: learn, planner: " + planner + "}\n",
       "x.yaml:5:30: modes[0].planner: course_options gives every mode a planner file already; give it in one place"},
      {"worlds: [quick]\nseeds: [1]\nmodes:\n  - {name: t, preset: learn, vehicle: none.yaml}\n",
       "x.yaml:4:30: modes[0].vehicle: no file ", /*prefix=*/true},
  });
}

TEST(ExperimentTest, TheCommittedExperimentsDecode) {
  // Every file in experiments/ decodes, and is named after its file.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(lagr::test_support::SourceDir() + "/experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_EQ(LoadExperiment(entry.path().string()).name, entry.path().stem().string()) << entry.path();
  }
  EXPECT_GE(files, 4) << "experiments/ holds " << files << " experiment files";
  const Experiment q = LoadExperiment(lagr::test_support::SourceDir() + "/experiments/attribution_quick.yaml");
  EXPECT_EQ(q.modes.size(), 9u);
  EXPECT_EQ(q.modes[0].seeds.size(), 8u);
  const Experiment a = LoadExperiment(lagr::test_support::SourceDir() + "/experiments/attribution.yaml");
  ASSERT_EQ(a.modes.size(), 6u);
  EXPECT_EQ(a.modes[2].name, "learn");
  EXPECT_EQ(a.modes[2].seeds.size(), 8u);
  EXPECT_EQ(a.modes[5].name, "learn-no-probing");
  EXPECT_EQ(a.modes[5].seeds.size(), 5u);
  // Shadows, auto exposure and a change of sun after run 1 on barrier and lane, as course options.
  const Experiment l = LoadExperiment(lagr::test_support::SourceDir() + "/experiments/lighting_change.yaml");
  ASSERT_EQ(l.worlds.size(), 2u);
  EXPECT_EQ(l.worlds[1].name, "lane");
  EXPECT_THAT(l.course_flags, ElementsAre("--shadows", "on", "--exposure", "auto", "--lighting", "09:00,15:00"));
  ASSERT_EQ(l.expectations.size(), 3u);
  EXPECT_EQ(l.expectations[0].Describe(), "barrier/learn: time_ratio run 3 vs geometry (iqm) <= 0.5");
  EXPECT_EQ(l.expectations[1].Describe(), "lane/learn: time_ratio run 3 vs geometry (iqm) <= 0.5");
  EXPECT_EQ(l.expectations[2].Describe(), "barrier/learn: run3_over_run1 (iqm) <= 0.5");
  const Experiment h = LoadExperiment(lagr::test_support::SourceDir() + "/experiments/heldout_barrier.yaml");
  ASSERT_EQ(h.worlds.size(), 8u);
  EXPECT_EQ(h.worlds[0].name, "barrier-1001");
  EXPECT_EQ(h.worlds[7].name, "barrier-1008");
  // The held-out evaluation: four worlds of each family, one lagr eval cell each.
  const Experiment e = LoadExperiment(lagr::test_support::SourceDir() + "/experiments/heldout_eval.yaml");
  EXPECT_EQ(e.task, ExperimentTask::kEval);
  ASSERT_EQ(e.worlds.size(), 20u);
  EXPECT_EQ(e.worlds[0].name, "barrier-1001");
  EXPECT_EQ(e.worlds[19].name, "mixed-1004");
  EXPECT_THAT(e.EvalGroups(), ElementsAre("barrier-*", "cul-de-sac-*", "lane-*", "grass-*", "mixed-*", "all"));
  const std::vector<SweepCell> cells = ExpandCells(e);
  ASSERT_EQ(cells.size(), 20u);
  EXPECT_THAT(cells[4].course_args, ElementsAre("eval", "{sweep}/worlds/cul-de-sac-1001.yaml", "--seed", "1", "--quiet"));
  EXPECT_EQ(cells[4].dir, "cells/cul-de-sac-1001/eval/seed-1");
}

}  // namespace
}  // namespace lagr::tools
