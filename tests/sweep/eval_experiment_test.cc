// Experiments of task eval (each world x seed one `lagr eval` cell): the file
// decodes to the cells' `lagr eval` arguments and every bad key is an error
// naming file:line:col; a cell is complete by its eval.json; the summary over
// hand-written eval.json files -- per world file, per family of generated
// worlds and over all -- against values worked out by hand, undefined metrics
// left out, the same bytes for the same cells; expectations and JUnit.
#include <filesystem>
#include <fstream>
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tests/sweep/experiment_file_helpers.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/sweep/eval_metrics.h"
#include "tools/sweep/eval_options.h"
#include "tools/sweep/experiment.h"
#include "tools/sweep/sweep_cell.h"
#include "tools/sweep/sweep_report.h"
#include "tools/sweep/sweep_summary.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::vector<std::string> kFeatures = {"all", "no-texture", "no-color", "only-color"};

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  return WriteTestFile(dir, name, text);
}

std::string ErrorOf(const std::string& text) { return ExperimentErrorOf(text, {"learn", "geometry"}, kFeatures); }

TEST(EvalExperimentTest, DecodesToEvalCellsOfOneModeNamedEval) {
  const std::string dir = lagr::test_support::FreshDir("eval_experiment_good");
  Write(dir, "vehicle.yaml", "# a vehicle file\n");
  const std::string path = Write(dir, "exp.yaml", R"(
task: eval
worlds: [quick, {family: lane, seeds: [1001, 1002]}]
seeds: [1, 7]
timeout_s: 600
eval: {features: no-color, points_per_frame: all, vehicle: vehicle.yaml}
expect:
  - {world: lane-*, metric: beyond_stereo_percent_correct, at_least: 80, on: ci_lower}
  - {world: all, mode: eval, metric: balanced_accuracy, at_most: 100}
)");
  const Experiment x = LoadExperiment(path, {"learn"}, kFeatures);
  EXPECT_EQ(x.task, ExperimentTask::kEval);
  ASSERT_EQ(x.modes.size(), 1u);
  EXPECT_EQ(x.modes[0].name, "eval");
  EXPECT_THAT(x.modes[0].seeds, ElementsAre(1, 7));
  EXPECT_EQ(x.runs, 1);
  const std::string vehicle = fs::absolute(dir + "/vehicle.yaml").lexically_normal().string();
  // The declarations' order, whatever the file's.
  EXPECT_THAT(x.eval_flags, ElementsAre("--points-per-frame", "all", "--features", "no-color", "--vehicle", vehicle));
  EXPECT_THAT(x.EvalGroups(), ElementsAre("quick", "lane-*", "all"));
  ASSERT_EQ(x.expectations.size(), 2u);
  EXPECT_EQ(x.expectations[0].Describe(), "lane-*/eval: beyond_stereo_percent_correct (ci_lower) >= 80");
  EXPECT_EQ(x.expectations[1].on, "iqm");

  const std::vector<SweepCell> cells = ExpandCells(x);
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].dir, "cells/quick/eval/seed-1");
  EXPECT_EQ(cells[3].dir, "cells/lane-1001/eval/seed-7");
  EXPECT_EQ(cells[3].mode, "eval");
  EXPECT_THAT(cells[3].course_args,
              ElementsAre("eval", "{sweep}/worlds/lane-1001.yaml", "--seed", "7", "--quiet", "--points-per-frame",
                          "all", "--features", "no-color", "--vehicle", vehicle));
  EXPECT_STREQ(CellResultFile(cells[3]), "eval.json");
  EXPECT_THAT(LaunchArguments(cells[3], "/tmp/sw", "/tmp/sw/t"),
              ElementsAre("eval", "/tmp/sw/worlds/lane-1001.yaml", "--seed", "7", "--quiet", "--points-per-frame",
                          "all", "--features", "no-color", "--vehicle", vehicle, "--out", "/tmp/sw/t"));
  // cells.tsv both ways (what a Slurm task reads).
  const std::vector<SweepCell> back = ParseCellsTsv(CellsTsv(cells), "cells.tsv");
  ASSERT_EQ(back.size(), cells.size());
  EXPECT_EQ(back[3].course_args, cells[3].course_args);
  EXPECT_STREQ(CellResultFile(back[3]), "eval.json");

  // Without an eval: map, the cells take lagr eval's defaults.
  const std::string plain = Write(dir, "plain.yaml", "task: eval\nworlds: [quick]\nseeds: [3]\n");
  EXPECT_THAT(ExpandCells(LoadExperiment(plain)).at(0).course_args,
              ElementsAre("eval", "quick", "--seed", "3", "--quiet"));
  EXPECT_THAT(LoadExperiment(plain).EvalGroups(), ElementsAre("quick"));
}

TEST(EvalExperimentTest, BadEvalFilesNameFileLineAndKey) {
  const std::string w = "task: eval\nworlds: [quick]\nseeds: [1]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {w + "modes: [learn]\n",
       "x.yaml:4:1: modes: not with task: eval (`lagr eval` drives once, in learn mode, with the vehicle file's "
       "learner; each world x seed is one cell; its options go in `eval:`)"},
      {w + "runs: 2\n", "x.yaml:4:1: runs: not with task: eval", },
      {w + "course_options: {stereo: ideal}\n", "x.yaml:4:1: course_options: not with task: eval"},
      {w + "eval: {points: 3}\n",
       "x.yaml:4:8: eval.points: unknown key (expected one of: points_per_frame, features, vehicle)"},
      {w + "eval: {features: colour}\n",
       "x.yaml:4:8: eval.features: 'colour' is not one of: all, no-texture, no-color, only-color"},
      {w + "eval: {features: ablation}\n",
       "x.yaml:4:8: eval.features: 'ablation' writes one result per setting; name one setting (an experiment a "
       "setting)"},
      {w + "eval: {points_per_frame: 0}\n", "x.yaml:4:8: eval.points_per_frame: 0 is out of range: must be [1, "},
      {w + "eval: {points_per_frame: many}\n", "x.yaml:4:8: eval.points_per_frame: expected a whole number >= 1 or 'all', got 'many'"},
      {w + "eval: {vehicle: nowhere.yaml}\n", "x.yaml:4:8: eval.vehicle: no file "},
      {"task: evaluate\nworlds: [quick]\nseeds: [1]\n", "x.yaml:1:1: task: 'evaluate' is not one of: course, eval"},
      {"task: eval\nworlds: [quick]\n", "x.yaml:1:1: <top level>: missing required key 'seeds'"},
      {"worlds: [quick]\nmodes: [learn]\nseeds: [1]\neval: {features: all}\n",
       "x.yaml:4:1: eval: only with task: eval (a course's options are course_options)"},
      {w + "expect: [{world: quick, metric: time_s, at_least: 1}]\n",
       "x.yaml:4:25: expect[0].metric: 'time_s' is not one of: percent_correct, within_stereo_percent_correct, "
       "beyond_stereo_percent_correct, obstacle_recall, ground_recall, balanced_accuracy, "
       "beyond_stereo_balanced_accuracy, beyond_stereo_obstacle_recall, always_ground_percent_correct, "
       "majority_percent_correct"},
      {w + "expect: [{world: lane-*, metric: percent_correct, at_least: 1}]\n",
       "x.yaml:4:11: expect[0].world: 'lane-*' is not a world group of this experiment (one of: quick; or all)"},
      {w + "expect: [{world: quick, mode: learn, metric: percent_correct, at_least: 1}]\n",
       "x.yaml:4:25: expect[0].mode: an experiment of task eval has the one mode 'eval'"},
      {w + "expect: [{world: quick, metric: percent_correct, run: 2, at_least: 1}]\n",
       "x.yaml:4:50: expect[0].run: unknown key (expected one of: world, mode, metric, on, at_most, at_least)"},
      {w + "expect: [{world: quick, metric: percent_correct, on: value, at_least: 1}]\n",
       "x.yaml:4:50: expect[0].on: 'value' is not one of: iqm, median, ci_lower, ci_upper"},
  };
  for (const auto& [yaml, error] : cases) {
    const std::string got = ErrorOf(yaml);
    EXPECT_EQ(got.substr(0, error.size()), error) << yaml;
  }
}

// The docs' table of the eval: options is the declarations' (EvalOptionsTable).
TEST(EvalExperimentTest, TheDocsHoldTheDeclaredOptionsTable) {
  const std::string docs = ReadFileToString(lagr::test_support::SourceDir() + "/docs/experiments.md");
  EXPECT_NE(docs.find(EvalOptionsTable()), std::string::npos) << "docs/experiments.md should hold:\n"
                                                               << EvalOptionsTable();
}

// A cell of task eval is complete by eval.json and a matching cell.json; a
// results.json alone (lagr eval writes one for its drive) does not make it so.
TEST(EvalExperimentTest, AnEvalCellIsCompleteByItsEvalJson) {
  const std::string dir = lagr::test_support::FreshDir("eval_cell_state");
  Experiment x;
  x.task = ExperimentTask::kEval;
  x.worlds = {{"quick", "quick"}};
  x.modes = {{kEvalModeName, {1}}};
  const std::vector<SweepCell> cells = ExpandCells(x);
  ASSERT_EQ(cells.size(), 1u);
  std::string tmp = MakeTemporaryCellFolder(dir, cells[0]);
  WriteFileAtomically(tmp + "/results.json", std::string_view("{}"));
  PublishCellFolder(dir, cells[0], tmp);
  EXPECT_EQ(ReadCellState(dir, cells[0]), CellState::kMissing);
  tmp = MakeTemporaryCellFolder(dir, cells[0]);
  WriteFileAtomically(tmp + "/eval.json", std::string_view("{}"));
  WriteFileAtomically(tmp + "/results.json", std::string_view("{}"));
  PublishCellFolder(dir, cells[0], tmp);
  EXPECT_EQ(ReadCellState(dir, cells[0]), CellState::kComplete);
  x.eval_flags = {"--points-per-frame", "5"};
  EXPECT_EQ(ReadCellState(dir, ExpandCells(x)[0]), CellState::kStale) << "other lagr eval arguments";
  // A course cell in the same place is judged by its results.json, as before (here made with other arguments).
  Experiment course;
  course.worlds = x.worlds;
  course.modes = {{kEvalModeName, {1}}};
  EXPECT_EQ(ReadCellState(dir, ExpandCells(course)[0]), CellState::kStale);
}

// One tally of eval.json, as `lagr eval` writes it (tools/eval/evaluation.cc).
nlohmann::json Tally(int64_t ground, int64_t ground_correct, int64_t obstacle, int64_t obstacle_correct) {
  const int64_t points = ground + obstacle, correct = ground_correct + obstacle_correct;
  const auto pct = [](int64_t a, int64_t b) { return b > 0 ? nlohmann::json(100.0 * a / b) : nlohmann::json(nullptr); };
  const nlohmann::json gr = pct(ground_correct, ground), orc = pct(obstacle_correct, obstacle);
  return {{"points", points},
          {"correct", correct},
          {"percent_correct", points > 0 ? 100.0 * correct / points : 0.0},
          {"ground", {{"points", ground}, {"correct", ground_correct}, {"recall", gr}}},
          {"obstacle", {{"points", obstacle}, {"correct", obstacle_correct}, {"recall", orc}}},
          {"balanced_accuracy",
           gr.is_null() || orc.is_null() ? nlohmann::json(nullptr) : nlohmann::json((gr.get<double>() + orc.get<double>()) / 2)},
          {"baselines",
           {{"always_ground", points > 0 ? 100.0 * ground / points : 0.0},
            {"majority", points > 0 ? 100.0 * std::max(ground, obstacle) / points : 0.0}}}};
}

void WriteEvalCell(const std::string& dir, const SweepCell& cell, const nlohmann::json& all,
                   const nlohmann::json& beyond) {
  const std::string tmp = MakeTemporaryCellFolder(dir, cell);
  const nlohmann::json j = {{"all", all},         {"within_stereo", all}, {"beyond_stereo", beyond},
                            {"seed", cell.seed},  {"reached_goal", true}, {"time_s", 40.0}};
  WriteFileAtomically(tmp + "/eval.json", std::string_view(j.dump(2)));
  WriteFileAtomically(tmp + "/eval.md", std::string_view("# eval\n"));
  PublishCellFolder(dir, cell, tmp);
}

double Metric(const EvalGroupSummary& g, const std::string& name, int* n = nullptr) {
  const Estimate& e = g.metrics.at(EvalMetricIndex(name));
  if (n) *n = e.n;
  return e.iqm;
}

// A world file `w` and four generated barrier worlds, one cell each:
//   cell          ground (correct)  obstacle (correct)  % correct  obstacle recall  beyond stereo
//   w             80 (76)           20 (14)             90         70               10 points, 9 correct
//   barrier-1001  60 (60)           40 (20)             80         50               10, 5
//   barrier-1002  60 (58)           40 (12)             70         30               10, 5
//   barrier-1003  50 (40)           50 (20)             60         40               10, 5
//   barrier-1004  100 (100)         0                   100        undefined        no points: undefined
class EvalSummaryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = lagr::test_support::FreshDir("eval_summary");
    x_.name = "hand-eval";
    x_.file = "hand-eval.yaml";
    x_.task = ExperimentTask::kEval;
    x_.runs = 1;
    x_.worlds = {{"w", "w"}};
    for (int seed = 1001; seed <= 1004; ++seed) {
      x_.worlds.push_back({"barrier-" + std::to_string(seed), GeneratedWorldFile("barrier-" + std::to_string(seed)),
                           "barrier", static_cast<uint64_t>(seed)});
    }
    x_.modes = {{kEvalModeName, {1}}};
    cells_ = ExpandCells(x_);
    const nlohmann::json beyond = Tally(5, 5, 5, 0);
    WriteEvalCell(dir_, cells_[0], Tally(80, 76, 20, 14), Tally(5, 5, 5, 4));
    WriteEvalCell(dir_, cells_[1], Tally(60, 60, 40, 20), beyond);
    WriteEvalCell(dir_, cells_[2], Tally(60, 58, 40, 12), beyond);
    WriteEvalCell(dir_, cells_[3], Tally(50, 40, 50, 20), beyond);
    WriteEvalCell(dir_, cells_[4], Tally(100, 100, 0, 0), Tally(0, 0, 0, 0));
  }

  SweepSummary Summary(stats::BootstrapOptions options = {}) const {
    return Summarize(SweepStatistics(x_, ReadCellResults(dir_, cells_), options));
  }

  std::string dir_;
  Experiment x_;
  std::vector<SweepCell> cells_;
};

TEST_F(EvalSummaryTest, GroupsAreWorldFilesFamiliesAndAll) {
  const SweepSummary s = Summary();
  ASSERT_EQ(s.eval_groups.size(), 3u);
  const EvalGroupSummary &w = s.eval_groups[0], &barrier = s.eval_groups[1], &all = s.eval_groups[2];
  EXPECT_EQ(w.group, "w");
  EXPECT_EQ(barrier.group, "barrier-*");
  EXPECT_THAT(barrier.worlds, ElementsAre("barrier-1001", "barrier-1002", "barrier-1003", "barrier-1004"));
  EXPECT_EQ(all.group, "all");
  EXPECT_THAT(std::vector<int>({barrier.cells, barrier.complete, all.cells, all.complete}), ElementsAre(4, 4, 5, 5));
  // Pooled point counts: all, truly obstacle, truly ground.
  EXPECT_THAT(std::vector<int64_t>({barrier.points, barrier.obstacle_points, barrier.ground_points}),
              ElementsAre(400, 130, 270));
  EXPECT_THAT(std::vector<int64_t>({all.points, all.obstacle_points, all.ground_points}), ElementsAre(500, 150, 350));
}

TEST_F(EvalSummaryTest, MetricsAreIqmAndMedianOverCellsUndefinedOnesLeftOut) {
  const SweepSummary s = Summary();
  const EvalGroupSummary &w = s.eval_groups[0], &barrier = s.eval_groups[1], &all = s.eval_groups[2];
  int n = 0;
  // One cell: its value, and an interval of no width.
  EXPECT_NEAR(Metric(w, "percent_correct", &n), 90.0, 1e-9);
  EXPECT_EQ(n, 1);
  EXPECT_NEAR(w.metrics[0].ci_lower, 90.0, 1e-9);
  EXPECT_NEAR(w.metrics[0].ci_upper, 90.0, 1e-9);
  // barrier-*: 60, 70, 80, 100: one trimmed at each end.
  EXPECT_NEAR(Metric(barrier, "percent_correct", &n), 75.0, 1e-9);
  EXPECT_EQ(n, 4);
  const Estimate& pc = barrier.metrics[0];
  EXPECT_NEAR(pc.median, 75.0, 1e-9);
  EXPECT_LE(pc.ci_lower, 75.0);
  EXPECT_GE(pc.ci_upper, 75.0);
  EXPECT_GE(pc.ci_lower, 60.0 - 1e-9);
  EXPECT_LE(pc.ci_upper, 100.0 + 1e-9);
  EXPECT_LT(pc.ci_lower, pc.ci_upper) << "four different values resampled";
  // all: 60, 70, 80, 90, 100.
  EXPECT_NEAR(Metric(all, "percent_correct", &n), 80.0, 1e-9);
  EXPECT_EQ(n, 5);
  // Obstacle recall: barrier-1004 has no obstacle point and is left out: 50, 30, 40 (mean of three).
  EXPECT_NEAR(Metric(barrier, "obstacle_recall", &n), 40.0, 1e-9);
  EXPECT_EQ(n, 3);
  EXPECT_NEAR(Metric(all, "obstacle_recall", &n), 45.0, 1e-9);  // 30, 40, 50, 70
  EXPECT_EQ(n, 4);
  // Balanced accuracy: (100 + 50) / 2, (96.67 + 30) / 2, (80 + 40) / 2.
  EXPECT_NEAR(Metric(barrier, "balanced_accuracy", &n), (75.0 + (100.0 * 58 / 60 + 30.0) / 2 + 60.0) / 3, 1e-9);
  EXPECT_EQ(n, 3);
  // Ground recall 100, 96.67, 80, 100: 80 and one 100 trimmed.
  EXPECT_NEAR(Metric(barrier, "ground_recall", &n), (100.0 * 58 / 60 + 100.0) / 2, 1e-9);
  EXPECT_EQ(n, 4);
  // Beyond stereo: barrier-1004 scored no point there, so its 0 % is no value.
  EXPECT_NEAR(Metric(barrier, "beyond_stereo_percent_correct", &n), 50.0, 1e-9);
  EXPECT_EQ(n, 3);
  EXPECT_NEAR(Metric(all, "beyond_stereo_percent_correct", &n), 50.0, 1e-9);  // 50, 50, 50, 90: 50, 50 kept
  EXPECT_EQ(n, 4);
  // The baselines: always GROUND 60, 60, 50, 100 -> 60; majority the same here.
  EXPECT_NEAR(Metric(barrier, "always_ground_percent_correct"), 60.0, 1e-9);
  EXPECT_NEAR(Metric(barrier, "majority_percent_correct"), 60.0, 1e-9);
  EXPECT_NEAR(Metric(w, "majority_percent_correct"), 80.0, 1e-9);

  // summary.json: the same numbers, null for no value, n the cells used.
  const nlohmann::json j = ToJson(s);
  EXPECT_EQ(j["task"], "eval");
  EXPECT_EQ(j["groups"][1]["group"], "barrier-*");
  EXPECT_NEAR(j["groups"][1]["metrics"]["percent_correct"]["iqm"].get<double>(), 75.0, 1e-9);
  EXPECT_EQ(j["groups"][1]["metrics"]["obstacle_recall"]["n"], 3);
  EXPECT_EQ(j["groups"][1]["obstacle_points"], 130);
  EXPECT_TRUE(j["cell_results"][4]["metrics"]["obstacle_recall"].is_null());
  EXPECT_TRUE(j["cell_results"][4]["metrics"]["beyond_stereo_percent_correct"].is_null());
  EXPECT_NEAR(j["cell_results"][0]["metrics"]["obstacle_recall"].get<double>(), 70.0, 1e-9);
  EXPECT_EQ(j["cell_results"][0]["report"], "cells/w/eval/seed-1/eval.md");
  const std::string csv = ToCsv(s);
  EXPECT_THAT(csv, HasSubstr("group,cells,complete,points,obstacle_points,ground_points,metric,n,median,iqm,"));
  EXPECT_THAT(csv, HasSubstr("\nbarrier-*,4,4,400,130,270,obstacle_recall,3,40,40,"));
  const std::string html = RenderSweepReportHtml(s);
  EXPECT_THAT(html, HasSubstr("<a href=\"cells/barrier-1003/eval/seed-1/eval.md\">eval.md</a>"));
  EXPECT_THAT(html, HasSubstr("<td><code>barrier-*</code></td>"));
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST_F(EvalSummaryTest, TheSameCellsGiveTheSameBytesAndTheSeedMovesTheIntervals) {
  const std::string a = ToJson(Summary()).dump(2);
  const std::string b = ToJson(Summary()).dump(2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(ToCsv(Summary()), ToCsv(Summary()));
  EXPECT_EQ(RenderSweepReportHtml(Summary()), RenderSweepReportHtml(Summary()));
  stats::BootstrapOptions other;
  other.seed = 99;
  const nlohmann::json c = ToJson(Summary(other));
  EXPECT_NE(c.dump(2), a) << "the intervals come from the seeded bootstrap";
  EXPECT_NEAR(c["groups"][1]["metrics"]["percent_correct"]["iqm"].get<double>(), 75.0, 1e-9) << "not the IQM";
}

TEST_F(EvalSummaryTest, ExpectationsPassFailAndGoToJUnit) {
  const std::string path = Write(dir_, "x.yaml",
                                 "task: eval\nworlds: [flat]\nseeds: [1]\nexpect:\n"
                                 "  - {world: flat, metric: percent_correct, at_least: 70, on: median}\n");
  Expectation pass = LoadExperiment(path).expectations.at(0);
  pass.world = "barrier-*";
  Expectation fail = pass;
  fail.metric = "obstacle_recall";
  fail.on = "ci_lower";
  fail.at_least = 60.0;
  x_.expectations = {pass, fail};
  const SweepSummary s = Summary();
  ASSERT_EQ(s.expectations.size(), 2u);
  EXPECT_TRUE(s.expectations[0].passed) << s.expectations[0].message;
  EXPECT_NEAR(s.expectations[0].measured, 75.0, 1e-9);
  EXPECT_FALSE(s.expectations[1].passed) << s.expectations[1].message;
  EXPECT_THAT(s.expectations[1].message, HasSubstr("barrier-*/eval: obstacle_recall (ci_lower) >= 60: measured "));
  EXPECT_THAT(s.expectations[1].message, HasSubstr("IQM 40, 95 % CI [") );
  EXPECT_THAT(s.expectations[1].message, HasSubstr("n = 3): FAILED"));
  EXPECT_EQ(SweepExitStatus(s), kExitCheckFailed);
  const std::string junit = JUnitXml(s.experiment, s.expectations);
  EXPECT_THAT(junit, HasSubstr("tests=\"2\" failures=\"1\" errors=\"0\""));
  EXPECT_THAT(junit, HasSubstr(path + ":5:5"));
}

TEST_F(EvalSummaryTest, AFailedCellCountsAndItsGroupHasNoValues) {
  CellFailure f;
  f.reason = "exit status 2";
  RecordCellFailure(dir_, cells_[0], f, "");
  const SweepSummary s = Summary();
  EXPECT_EQ(s.eval_groups[0].failed, 1);
  EXPECT_EQ(s.eval_groups[0].complete, 0);
  EXPECT_EQ(s.eval_groups[0].metrics[0].n, 0);
  EXPECT_TRUE(ToJson(s)["groups"][0]["metrics"]["percent_correct"].is_null());
  EXPECT_EQ(s.eval_groups[2].metrics[0].n, 4);
  EXPECT_EQ(SweepExitStatus(s), kExitCellsIncomplete);
}

}  // namespace
}  // namespace lagr::tools
