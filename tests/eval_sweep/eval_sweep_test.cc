// A sweep of task eval for real: `lagr sweep` runs two `lagr eval` cells --
// `quick` and the generated `cul-de-sac-1001` -- into
// LAGR_BINARY_DIR/test-out/eval_sweep (about 2 minutes on 2 shared cores),
// and its summary's figures are those of the cells' own eval.json: each world
// group of one cell holds that cell's values, `all` the mean of the two (an
// IQM of two values) and the pooled point counts. A second run (--collect)
// writes the same bytes; a failing expectation exits 3 with a JUnit failure.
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
using lagr::test_support::ProgramRun;

std::string SweepDir() { return lagr::test_support::BinaryDir() + "/test-out/eval_sweep"; }

constexpr const char* kExperiment = R"(task: eval
worlds: [quick, {family: cul-de-sac, seeds: [1001]}]
seeds: [1]
timeout_s: 900
expect:
  - {world: all, metric: percent_correct, at_least: 50}
)";

// Each summary metric and where it is in a cell's eval.json.
const std::vector<std::pair<std::string, nlohmann::json::json_pointer>> kMetrics = {
    {"percent_correct", nlohmann::json::json_pointer("/all/percent_correct")},
    {"within_stereo_percent_correct", nlohmann::json::json_pointer("/within_stereo/percent_correct")},
    {"beyond_stereo_percent_correct", nlohmann::json::json_pointer("/beyond_stereo/percent_correct")},
    {"obstacle_recall", nlohmann::json::json_pointer("/all/obstacle/recall")},
    {"ground_recall", nlohmann::json::json_pointer("/all/ground/recall")},
    {"balanced_accuracy", nlohmann::json::json_pointer("/all/balanced_accuracy")},
    {"beyond_stereo_balanced_accuracy", nlohmann::json::json_pointer("/beyond_stereo/balanced_accuracy")},
    {"beyond_stereo_obstacle_recall", nlohmann::json::json_pointer("/beyond_stereo/obstacle/recall")},
    {"always_ground_percent_correct", nlohmann::json::json_pointer("/all/baselines/always_ground")},
    {"majority_percent_correct", nlohmann::json::json_pointer("/all/baselines/majority")},
};

ProgramRun Sweep(const std::string& experiment, const std::string& flags, const std::string& capture) {
  return lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + experiment + " --out '" + SweepDir() + "' " + flags, capture);
}

nlohmann::json Json(const std::string& path) { return nlohmann::json::parse(ReadFileToString(path)); }

class EvalSweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(SweepDir());
    const std::string dir = lagr::test_support::FreshDir("eval_sweep_files");
    std::ofstream(dir + "/two.yaml") << kExperiment;
    experiment_ = new std::string(dir + "/two.yaml");
    first_ = new ProgramRun(Sweep(*experiment_, "--jobs 1", lagr::test_support::FreshDir("eval_sweep_first")));
    std::printf("sweep: exit %d\n%s%s", first_->exit_status, first_->out.c_str(), first_->err.c_str());
  }
  static void TearDownTestSuite() {
    delete first_;
    delete experiment_;
  }

  static ProgramRun* first_;
  static std::string* experiment_;
};
ProgramRun* EvalSweepTest::first_ = nullptr;
std::string* EvalSweepTest::experiment_ = nullptr;

TEST_F(EvalSweepTest, EachCellIsOneLagrEvalInItsFolder) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  EXPECT_THAT(first_->err, HasSubstr("sweep: 2/2 cells done (0 skipped), 0 failed, 0 left (0 running)"));
  for (const char* cell : {"cells/quick/eval/seed-1", "cells/cul-de-sac-1001/eval/seed-1"}) {
    const std::string dir = SweepDir() + "/" + cell;
    EXPECT_TRUE(fs::is_regular_file(dir + "/eval.md")) << cell;
    const nlohmann::json args = Json(dir + "/cell.json")["args"];
    EXPECT_EQ(args[0], "eval") << cell;
    EXPECT_EQ(Json(dir + "/eval.json")["seed"], 1) << cell;
  }
  EXPECT_EQ(Json(SweepDir() + "/cells/cul-de-sac-1001/eval/seed-1/cell.json")["args"][1],
            "{sweep}/worlds/cul-de-sac-1001.yaml");
  EXPECT_THAT(first_->out, HasSubstr("expect all/eval: percent_correct (iqm) >= 50: measured "));
}

TEST_F(EvalSweepTest, TheSummaryHoldsTheCellsOwnFigures) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  const nlohmann::json s = Json(SweepDir() + "/summary.json");
  const nlohmann::json quick = Json(SweepDir() + "/cells/quick/eval/seed-1/eval.json");
  const nlohmann::json pocket = Json(SweepDir() + "/cells/cul-de-sac-1001/eval/seed-1/eval.json");
  ASSERT_EQ(s["groups"].size(), 3u);
  EXPECT_EQ(s["task"], "eval");
  EXPECT_EQ(s["groups"][0]["group"], "quick");
  EXPECT_EQ(s["groups"][1]["group"], "cul-de-sac-*");
  EXPECT_EQ(s["groups"][2]["group"], "all");
  for (const auto& [name, where] : kMetrics) {
    const nlohmann::json& q = quick[where];
    const nlohmann::json& p = pocket[where];
    std::printf("%s: quick %s, cul-de-sac-1001 %s, summary all %s\n", name.c_str(), q.dump().c_str(),
                p.dump().c_str(), s["groups"][2]["metrics"][name].dump().c_str());
    ASSERT_TRUE(q.is_number() && p.is_number()) << name << ": both worlds have obstacles and beyond-stereo points";
    const nlohmann::json& gq = s["groups"][0]["metrics"][name];
    const nlohmann::json& gp = s["groups"][1]["metrics"][name];
    const nlohmann::json& ga = s["groups"][2]["metrics"][name];
    EXPECT_EQ(gq["n"], 1) << name;
    EXPECT_NEAR(gq["iqm"].get<double>(), q.get<double>(), 1e-9) << name;
    EXPECT_NEAR(gq["median"].get<double>(), q.get<double>(), 1e-9) << name;
    EXPECT_NEAR(gq["ci_lower"].get<double>(), q.get<double>(), 1e-9) << name;
    EXPECT_NEAR(gp["iqm"].get<double>(), p.get<double>(), 1e-9) << name;
    EXPECT_EQ(ga["n"], 2) << name;
    const double mean = (q.get<double>() + p.get<double>()) / 2;
    EXPECT_NEAR(ga["iqm"].get<double>(), mean, 1e-9) << name;
    EXPECT_NEAR(ga["median"].get<double>(), mean, 1e-9) << name;
    // Two strata (a world file, a family) of one cell each: no spread to resample.
    EXPECT_NEAR(ga["ci_lower"].get<double>(), mean, 1e-9) << name;
    EXPECT_NEAR(ga["ci_upper"].get<double>(), mean, 1e-9) << name;
    EXPECT_NEAR(s["cell_results"][1]["metrics"][name].get<double>(), p.get<double>(), 1e-9) << name;
  }
  const auto points = [](const nlohmann::json& e, const char* p) { return e[nlohmann::json::json_pointer(p)].get<int64_t>(); };
  EXPECT_EQ(s["groups"][2]["points"].get<int64_t>(), points(quick, "/all/points") + points(pocket, "/all/points"));
  EXPECT_EQ(s["groups"][2]["obstacle_points"].get<int64_t>(),
            points(quick, "/all/obstacle/points") + points(pocket, "/all/obstacle/points"));
  EXPECT_EQ(s["groups"][1]["ground_points"].get<int64_t>(), points(pocket, "/all/ground/points"));
  EXPECT_GT(points(quick, "/all/obstacle/points"), 0);
  const std::string html = ReadFileToString(SweepDir() + "/summary.html");
  EXPECT_THAT(html, HasSubstr("<a href=\"cells/quick/eval/seed-1/eval.md\">eval.md</a>"));
}

TEST_F(EvalSweepTest, CollectingAgainWritesTheSameBytesAndAFailedExpectationExitsThree) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  const std::string before = ReadFileToString(SweepDir() + "/summary.json");
  const std::string csv = ReadFileToString(SweepDir() + "/summary.csv");
  const ProgramRun again = Sweep(*experiment_, "--collect", lagr::test_support::FreshDir("eval_sweep_again"));
  EXPECT_EQ(again.exit_status, 0) << again.err;
  EXPECT_EQ(ReadFileToString(SweepDir() + "/summary.json"), before);
  EXPECT_EQ(ReadFileToString(SweepDir() + "/summary.csv"), csv);
  // The same cells with an expectation they do not meet.
  const std::string dir = lagr::test_support::FreshDir("eval_sweep_failing");
  std::string text = kExperiment;
  text.replace(text.find("at_least: 50"), 12, "at_least: 99.9");
  std::ofstream(dir + "/two.yaml") << text;
  const ProgramRun failing = Sweep(dir + "/two.yaml", "--collect", dir);
  EXPECT_EQ(failing.exit_status, 3) << failing.out << failing.err;
  EXPECT_THAT(failing.out, HasSubstr("expect all/eval: percent_correct (iqm) >= 99.9: measured "));
  EXPECT_THAT(failing.out, HasSubstr("): FAILED"));
  EXPECT_THAT(ReadFileToString(SweepDir() + "/junit.xml"), HasSubstr("failures=\"1\""));
}

}  // namespace
}  // namespace lagr::tools
