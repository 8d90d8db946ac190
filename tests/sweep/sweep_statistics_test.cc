// The sweep's statistics on cells written by hand, against values worked out
// by hand: IQM and median of run times, per-seed ratios to run 1, paired time
// ratios between modes (only seeds both ran), the probability of improvement,
// reached-goal rates, pooling over worlds; the summary's bytes depend only on
// the results and the bootstrap seed; expectations and their JUnit file.
#include "tools/sweep/sweep_statistics.h"

#include <filesystem>
#include <fstream>
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"
#include "tools/sweep/sweep_summary.h"
#include "tools/sweep/sweep_report.h"

namespace lagr::tools {
namespace {

using ::testing::HasSubstr;

Experiment TwoWorlds() {
  Experiment x;
  x.name = "hand";
  x.file = "hand.yaml";
  x.worlds = {{"a", "a"}, {"b", "b"}};
  x.modes = {{"learn", {1, 2, 3, 4, 5}}, {"geometry", {1, 2, 3, 4, 5}}};
  x.runs = 3;
  return x;
}

const SweepCell& CellOf(const std::vector<SweepCell>& cells, const std::string& world, const std::string& mode,
                        int seed) {
  for (const SweepCell& c : cells) {
    if (c.world == world && c.mode == mode && c.seed == seed) return c;
  }
  throw std::runtime_error("no such cell");
}

void WriteComplete(const std::string& dir, const SweepCell& cell, const std::vector<double>& times,
                   const std::vector<bool>& reached, std::optional<double> time_limit_s = std::nullopt) {
  const std::string tmp = MakeTemporaryCellFolder(dir, cell);
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t k = 0; k < times.size(); ++k) {
    runs.push_back({{"run", k + 1}, {"time_s", times[k]}, {"reached_goal", static_cast<bool>(reached[k])}});
  }
  nlohmann::json results = {{"seed", cell.seed}, {"output_digest", "d" + std::to_string(cell.index)}, {"runs", runs}};
  if (time_limit_s) results["time_limit_s"] = *time_limit_s;
  WriteFileAtomically(tmp + "/results.json", std::string_view(results.dump()));
  PublishCellFolder(dir, cell, tmp);
}

class SweepStatisticsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = lagr::test_support::FreshDir("sweep_statistics");
    x_ = TwoWorlds();
    cells_ = ExpandCells(x_);
    // World a, learn: run 1 (90, 80, 130, 60, 300; seed 5 not reached), run 3 (45, 40, 26, 30, 60).
    const double run1[] = {90, 80, 130, 60, 300};
    const double run3[] = {45, 40, 26, 30, 60};
    for (int s = 1; s <= 5; ++s) {
      WriteComplete(dir_, CellOf(cells_, "a", "learn", s), {run1[s - 1], 50, run3[s - 1]}, {s != 5, true, true});
    }
    // World a, geometry: run 3 (90, 40, 52, 30); seed 5 failed.
    const double geometry3[] = {90, 40, 52, 30};
    for (int s = 1; s <= 4; ++s) WriteComplete(dir_, CellOf(cells_, "a", "geometry", s), {100, 100, geometry3[s - 1]}, {true, true, true});
    CellFailure f;
    f.reason = "exit status 2";
    f.stderr_tail = "lagr: something\nlagr: the last line\n";
    RecordCellFailure(dir_, CellOf(cells_, "a", "geometry", 5), f, "");
    // World b, learn: two seeds, run 3 / run 1 = 0.25 and 1.0; the rest never ran.
    WriteComplete(dir_, CellOf(cells_, "b", "learn", 1), {100, 50, 25}, {true, true, true});
    WriteComplete(dir_, CellOf(cells_, "b", "learn", 2), {40, 40, 40}, {true, true, true});
    WriteFileAtomically(dir_ + "/" + CellOf(cells_, "a", "learn", 1).dir + "/report.html", std::string_view("<html>"));
  }

  SweepStatistics Statistics(stats::BootstrapOptions options = {}) const {
    return SweepStatistics(x_, ReadCellResults(dir_, cells_), options);
  }

  std::string dir_;
  Experiment x_;
  std::vector<SweepCell> cells_;
};

TEST_F(SweepStatisticsTest, ReadsCellStates) {
  const std::vector<CellResult> r = ReadCellResults(dir_, cells_);
  EXPECT_EQ(r[CellOf(cells_, "a", "learn", 1).index].state, CellState::kComplete);
  EXPECT_TRUE(r[CellOf(cells_, "a", "learn", 1).index].has_report);
  EXPECT_FALSE(r[CellOf(cells_, "a", "learn", 2).index].has_report);
  EXPECT_EQ(r[CellOf(cells_, "a", "geometry", 5).index].state, CellState::kFailed);
  EXPECT_EQ(r[CellOf(cells_, "a", "geometry", 5).index].failure, "exit status 2: lagr: something | lagr: the last line");
  EXPECT_EQ(r[CellOf(cells_, "b", "geometry", 1).index].state, CellState::kMissing);
}

TEST_F(SweepStatisticsTest, TimesAreIqmAndMedianOverSeeds) {
  const Estimate e = Statistics().TimeAt("a", "learn", 1);
  EXPECT_EQ(e.n, 5);
  EXPECT_DOUBLE_EQ(e.iqm, (80.0 + 90.0 + 130.0) / 3.0);  // the unreached 300 s and the best 60 s trimmed
  EXPECT_DOUBLE_EQ(e.median, 90.0);
  EXPECT_LE(e.ci_lower, e.iqm);
  EXPECT_GE(e.ci_upper, e.iqm);
  EXPECT_GE(e.ci_lower, 60.0);
  EXPECT_LE(e.ci_upper, 300.0);
}

TEST_F(SweepStatisticsTest, ARunEndedEarlyWithoutReachingTheGoalCountsAtTheTimeLimit) {
  // World b, geometry: seed 1's run 3 tipped 10 s in (a 240 s course); seed 2
  // reached the goal in 60 s. Counted at its 10 s the tip would be the faster.
  WriteComplete(dir_, CellOf(cells_, "b", "geometry", 1), {70, 70, 10}, {true, true, false}, 240.0);
  WriteComplete(dir_, CellOf(cells_, "b", "geometry", 2), {70, 70, 60}, {true, true, true}, 240.0);
  const std::vector<CellResult> r = ReadCellResults(dir_, cells_);
  EXPECT_THAT(r[CellOf(cells_, "b", "geometry", 1).index].times_s, ::testing::ElementsAre(70.0, 70.0, 240.0));
  const Estimate e = Statistics().TimeAt("b", "geometry", 3);
  EXPECT_EQ(e.n, 2);
  EXPECT_DOUBLE_EQ(e.iqm, (240.0 + 60.0) / 2.0) << "the early end counted at " << e.iqm * 2 - 60.0 << " s";
  EXPECT_DOUBLE_EQ(e.ci_upper, 240.0);
}

TEST_F(SweepStatisticsTest, RatiosToRunOneArePerSeed) {
  // Per seed run 3 / run 1: 0.5, 0.5, 0.2, 0.5, 0.2.
  const Estimate a = Statistics().RatioToRun1("a", "learn", 3);
  EXPECT_EQ(a.n, 5);
  EXPECT_NEAR(a.iqm, (0.2 + 0.5 + 0.5) / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.median, 0.5);
  EXPECT_GE(a.ci_lower, 0.2 - 1e-12);
  EXPECT_LE(a.ci_upper, 0.5 + 1e-12);
  // All worlds: b adds 0.25 and 1.0; seven values, one trimmed at each end.
  const Estimate all = Statistics().RatioToRun1("all", "learn", 3);
  EXPECT_EQ(all.n, 7);
  EXPECT_NEAR(all.iqm, (0.2 + 0.25 + 0.5 + 0.5 + 0.5) / 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(all.median, 0.5);
}

TEST_F(SweepStatisticsTest, ModeComparisonsPairBySeed) {
  const ModeComparison c = Statistics().Compare("a", "learn", "geometry", 3);
  // Seeds 1-4 ran both: 45/90, 40/40, 26/52, 30/30 = 0.5, 1, 0.5, 1.
  EXPECT_EQ(c.paired_seeds, 4);
  EXPECT_EQ(c.time_ratio.n, 4);
  EXPECT_DOUBLE_EQ(c.time_ratio.iqm, 0.75);
  EXPECT_DOUBLE_EQ(c.time_ratio.median, 0.75);
  // All pairs of learn's five run-3 times and geometry's four: 13 wins (ties half) of 20.
  EXPECT_DOUBLE_EQ(c.probability_of_improvement.value, 0.65);
  EXPECT_LE(c.probability_of_improvement.ci_lower, 0.65);
  EXPECT_GE(c.probability_of_improvement.ci_upper, 0.65);
  EXPECT_EQ(Statistics().IncompleteCells("a", "geometry"), 1);
  EXPECT_EQ(Statistics().IncompleteCells("all", "geometry"), 6);
}

// Generated courses of one family, each run at one seed, are one stratum over
// all worlds: the interval has the spread of the courses (a stratum per course
// would hold one value each, and every resample would be the same); a world
// file stays a stratum of its own.
TEST(SweepStatisticsStrataTest, GeneratedWorldsOfAFamilyAreOneStratum) {
  const std::string dir = lagr::test_support::FreshDir("sweep_statistics_strata");
  Experiment x;
  x.name = "heldout";
  x.file = "heldout.yaml";
  x.worlds = {{"quick", "quick"}};
  for (int g = 1001; g <= 1008; ++g) {
    ExperimentWorld w;
    w.name = "barrier-" + std::to_string(g);
    w.argument = w.name + ".yaml";
    w.family = "barrier";
    w.generator_seed = static_cast<uint64_t>(g);
    x.worlds.push_back(w);
  }
  x.modes = {{"learn", {1}}, {"geometry", {1}}};
  x.runs = 1;
  const std::vector<SweepCell> cells = ExpandCells(x);
  const SweepStatistics none(x, ReadCellResults(dir, cells));
  const std::vector<std::vector<std::string>> strata = none.StrataOf("all");
  ASSERT_EQ(strata.size(), 2u);
  EXPECT_EQ(strata[0], std::vector<std::string>{"quick"});
  EXPECT_EQ(strata[1].size(), 8u);
  EXPECT_EQ(strata[1].front(), "barrier-1001");
  EXPECT_EQ(none.StrataOf("barrier-1003"), std::vector<std::vector<std::string>>{{"barrier-1003"}});
  // learn / geometry per course: 0.4, 0.5, ..., 1.1; quick 1.0.
  for (int g = 0; g < 8; ++g) {
    const std::string w = "barrier-" + std::to_string(1001 + g);
    WriteComplete(dir, CellOf(cells, w, "learn", 1), {40.0 + 10.0 * g}, {true});
    WriteComplete(dir, CellOf(cells, w, "geometry", 1), {100.0}, {true});
  }
  const ModeComparison c = SweepStatistics(x, ReadCellResults(dir, cells)).Compare("all", "learn", "geometry", 1);
  EXPECT_EQ(c.paired_seeds, 8);
  EXPECT_NEAR(c.time_ratio.iqm, 0.75, 1e-9);  // the middle four of 0.4..1.1
  EXPECT_LT(c.time_ratio.ci_lower, 0.65) << "the courses' spread is in the interval";
  EXPECT_GT(c.time_ratio.ci_upper, 0.85);
  EXPECT_GT(c.time_ratio.ci_lower, 0.4);
  EXPECT_LT(c.time_ratio.ci_upper, 1.1);
}

TEST_F(SweepStatisticsTest, ReachedGoalRates) {
  EXPECT_DOUBLE_EQ(Statistics().ReachedGoalRate("a", "learn", 0).value, 14.0 / 15.0);
  EXPECT_EQ(Statistics().ReachedGoalRate("a", "learn", 0).n, 15);
  EXPECT_DOUBLE_EQ(Statistics().ReachedGoalRate("a", "learn", 1).value, 0.8);
  EXPECT_DOUBLE_EQ(Statistics().ReachedGoalRate("a", "learn", 3).value, 1.0);
  EXPECT_DOUBLE_EQ(Statistics().ReachedGoalRate("all", "learn", 1).value, 6.0 / 7.0);
  EXPECT_EQ(Statistics().ReachedGoalRate("b", "geometry", 0).n, 0);
}

TEST_F(SweepStatisticsTest, SameResultsGiveTheSameSummaryBytes) {
  const SweepSummary a = Summarize(Statistics());
  const SweepSummary b = Summarize(Statistics());
  EXPECT_EQ(ToJson(a).dump(2), ToJson(b).dump(2));
  EXPECT_EQ(RenderSweepReportHtml(a), RenderSweepReportHtml(b));
  EXPECT_EQ(ToCsv(a), ToCsv(b));
  // Another bootstrap seed moves the intervals, not the point estimates.
  const SweepSummary c = Summarize(Statistics({2000, 0.95, 2}));
  EXPECT_NE(ToJson(a).dump(2), ToJson(c).dump(2));
  EXPECT_EQ(a.groups[0].runs[0].time_s.iqm, c.groups[0].runs[0].time_s.iqm);
  // Written files are those bytes.
  WriteSweepSummary(a, dir_);
  EXPECT_EQ(ReadFileToString(dir_ + "/summary.json"), ToJson(a).dump(2) + "\n");
}

TEST_F(SweepStatisticsTest, SummaryHoldsComparisonsAndLinksCells) {
  const SweepSummary s = Summarize(Statistics());
  EXPECT_EQ(s.cells, 20);
  EXPECT_EQ(s.complete, 11);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.missing, 8);
  ASSERT_EQ(s.groups.size(), 4u);
  EXPECT_NEAR(s.groups[0].last_over_first.iqm, 0.4, 1e-12);
  // learn vs geometry at runs 1..3, for a, b and all.
  EXPECT_EQ(s.comparisons.size(), 9u);
  EXPECT_EQ(s.all_worlds.size(), 2u);
  EXPECT_TRUE(s.attribution.empty());
  const std::string html = RenderSweepReportHtml(s);
  EXPECT_THAT(html, HasSubstr("<a href=\"cells/a/learn/seed-1/report.html\">report</a>"));
  EXPECT_THAT(html, HasSubstr("<a href=\"cells/a/geometry/seed-5/failed.json\">failed.json</a>"));
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("http://www.w3.org/2000/svg\" href")));
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);  // self-contained
  const std::string csv = ToCsv(s);
  EXPECT_THAT(csv, HasSubstr("a,learn,3,5,5,1,40,"));
}

TEST_F(SweepStatisticsTest, AttributionComparesLearnNoXWithLearn) {
  x_.modes.push_back({"learn-no-far", {1, 2}});
  cells_ = ExpandCells(x_);
  // Cells of the earlier modes keep their folders (their arguments did not change).
  WriteComplete(dir_, CellOf(cells_, "a", "learn-no-far", 1), {90, 90, 90}, {true, true, true});
  WriteComplete(dir_, CellOf(cells_, "a", "learn-no-far", 2), {80, 80, 60}, {true, true, true});
  const SweepSummary s = Summarize(Statistics());
  ASSERT_EQ(s.attribution.size(), 9u);  // runs 1..3, each for a, b and all
  for (std::size_t i = 0; i < s.attribution.size(); ++i) {
    EXPECT_EQ(s.attribution[i].component, "far");
    EXPECT_EQ(s.attribution[i].comparison.baseline, "learn");
    EXPECT_EQ(s.attribution[i].comparison.run, static_cast<int>(i / 3) + 1) << "entry " << i;
  }
  const Attribution& last_a = s.attribution[6];
  ASSERT_EQ(last_a.comparison.world, "a");
  // Per seed, last run: 90/45 = 2, 60/40 = 1.5.
  EXPECT_DOUBLE_EQ(last_a.comparison.time_ratio.iqm, 1.75);
  const nlohmann::json j = ToJson(s);
  EXPECT_DOUBLE_EQ(j["attribution"][6]["rise_percent"]["iqm"].get<double>(), 75.0);
  EXPECT_EQ(j["attribution"][6]["run"].get<int>(), 3);
  // Earlier runs too: run 1 is learn's own times (ratio 1), run 2 90/50 and 80/50.
  EXPECT_EQ(s.attribution[0].comparison.world, "a");
  EXPECT_DOUBLE_EQ(s.attribution[0].comparison.time_ratio.iqm, 1.0);
  EXPECT_EQ(s.attribution[3].comparison.world, "a");
  EXPECT_NEAR(s.attribution[3].comparison.time_ratio.iqm, 1.7, 1e-12);
}

// A mode that runs its preset with its own planner file is paired, by seed,
// with the same preset as shipped, at every run.
TEST_F(SweepStatisticsTest, AModeWithItsOwnPlannerFileIsComparedWithItsPreset) {
  x_.modes.push_back({.name = "learn-tuned", .seeds = {1, 2}, .preset = "learn",
                      .course_flags = {"--planner", "/abs/tuned.yaml"}});
  cells_ = ExpandCells(x_);
  EXPECT_EQ(CellOf(cells_, "a", "learn-tuned", 1).course_args.back(), "/abs/tuned.yaml");
  WriteComplete(dir_, CellOf(cells_, "a", "learn-tuned", 1), {45, 50, 45}, {true, true, true});
  WriteComplete(dir_, CellOf(cells_, "a", "learn-tuned", 2), {40, 50, 80}, {true, true, true});
  const SweepSummary s = Summarize(Statistics());
  std::vector<const ModeComparison*> tuned;
  for (const ModeComparison& c : s.comparisons) {
    if (c.mode == "learn-tuned") tuned.push_back(&c);
  }
  ASSERT_EQ(tuned.size(), 9u) << "runs 1..3, each for a, b and all";
  EXPECT_EQ(tuned[0]->baseline, "learn");
  EXPECT_EQ(tuned[0]->world, "a");
  EXPECT_EQ(tuned[0]->paired_seeds, 2);
  // Run 1 per seed: 45/90 = 0.5, 40/80 = 0.5; run 3: 45/45 = 1, 80/40 = 2.
  EXPECT_DOUBLE_EQ(tuned[0]->time_ratio.iqm, 0.5);
  EXPECT_EQ(tuned[6]->run, 3);
  EXPECT_DOUBLE_EQ(tuned[6]->time_ratio.iqm, 1.5);
  EXPECT_TRUE(s.attribution.empty()) << "not a learn-no-* mode";
}

Expectation Expect(const std::string& metric, const std::string& on, std::optional<double> at_most,
                   std::optional<double> at_least, int run = 0, const std::string& baseline = "") {
  return {.world = "a", .mode = "learn", .metric = metric, .run = run, .baseline = baseline, .on = on,
          .at_most = at_most, .at_least = at_least, .location = "hand.yaml:1:1"};
}

TEST_F(SweepStatisticsTest, ExpectationsPassFailOrErr) {
  x_.expectations = {
      Expect("run3_over_run1", "iqm", 0.45, std::nullopt, 3),     // 0.4: passes
      Expect("run3_over_run1", "median", 0.45, std::nullopt, 3),  // 0.5: fails
      Expect("time_ratio", "iqm", 1.0, std::nullopt, 0, "geometry"),  // geometry seed 5 failed: error
      Expect("reached_goal_rate", "value", std::nullopt, 0.9),        // 14/15: passes
      Expect("reached_goal_rate", "value", std::nullopt, 0.9, 1),     // 0.8: fails
      Expect("time_s", "ci_upper", 400.0, 10.0, 1),                   // within: passes
  };
  const SweepSummary s = Summarize(Statistics());
  ASSERT_EQ(s.expectations.size(), 6u);
  EXPECT_TRUE(s.expectations[0].passed) << s.expectations[0].message;
  EXPECT_FALSE(s.expectations[1].passed);
  EXPECT_DOUBLE_EQ(s.expectations[1].measured, 0.5);
  EXPECT_THAT(s.expectations[1].message,
              HasSubstr("a/learn: run3_over_run1 (median) <= 0.45: measured 0.5 (IQM 0.4, 95 % CI ["));
  EXPECT_THAT(s.expectations[1].message, HasSubstr("n = 5): FAILED"));
  EXPECT_FALSE(s.expectations[2].passed);
  EXPECT_EQ(s.expectations[2].incomplete_cells, 1);
  EXPECT_THAT(s.expectations[2].message, HasSubstr("ERROR: 1 cells not complete"));
  EXPECT_TRUE(s.expectations[3].passed) << s.expectations[3].message;
  EXPECT_FALSE(s.expectations[4].passed);
  EXPECT_DOUBLE_EQ(s.expectations[4].measured, 0.8);
  EXPECT_TRUE(s.expectations[5].passed) << s.expectations[5].message;
  EXPECT_EQ(SweepExitStatus(s), kExitCellsIncomplete);

  const std::string xml = JUnitXml("hand", s.expectations);
  EXPECT_THAT(xml, HasSubstr("<testsuite name=\"hand\" tests=\"6\" failures=\"2\" errors=\"1\" skipped=\"0\">"));
  EXPECT_THAT(xml, HasSubstr("<testcase classname=\"lagr.sweep.hand\" name=\"a/learn: run3_over_run1 (iqm) &lt;= 0.45\"/>"));
  EXPECT_THAT(xml, HasSubstr("<failure type=\"expectation\" message=\"a/learn: run3_over_run1 (median) &lt;= 0.45: measured 0.5"));
  EXPECT_THAT(xml, HasSubstr("<error type=\"expectation\""));
  std::size_t testcases = 0;
  for (std::size_t p = xml.find("<testcase"); p != std::string::npos; p = xml.find("<testcase", p + 1)) ++testcases;
  EXPECT_EQ(testcases, 6u);
}

}  // namespace
}  // namespace lagr::tools
