// experiments/smoke.yaml swept for real: `lagr sweep --jobs 2` runs its four
// cells (quick, learn and geometry, seeds 1 and 2, two runs) as `lagr course`
// processes into LAGR_BINARY_DIR/test-out/sweep_smoke (the Slurm test,
// tests/slurm/, compares its cells with these). Checks every cell's folder,
// the summary files and expectations; that a second sweep runs nothing and
// writes the same bytes; and that a failed expectation exits 3, naming the
// measured value, with a JUnit failure.
#include <filesystem>
#include <fstream>
#include <regex>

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

std::string SweepDir() { return lagr::test_support::BinaryDir() + "/test-out/sweep_smoke"; }

const char* const kCells[] = {"cells/quick/learn/seed-1", "cells/quick/learn/seed-2", "cells/quick/geometry/seed-1",
                              "cells/quick/geometry/seed-2"};
const char* const kSummaryFiles[] = {"summary.json", "summary.csv", "summary.html", "junit.xml"};

ProgramRun Sweep(const std::string& experiment, const std::string& out, const std::string& capture) {
  return lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + experiment + " --out '" + out + "' --jobs 2", capture);
}

class SmokeSweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(SweepDir());  // a fresh sweep: old cells would be skipped
    first_ = new ProgramRun(Sweep("experiments/smoke.yaml", SweepDir(), lagr::test_support::FreshDir("smoke_first")));
    std::printf("first sweep: exit %d\n%s%s", first_->exit_status, first_->out.c_str(), first_->err.c_str());
  }
  static void TearDownTestSuite() { delete first_; }
  static nlohmann::json Json(const std::string& path) { return nlohmann::json::parse(ReadFileToString(path)); }

  static ProgramRun* first_;
};
ProgramRun* SmokeSweepTest::first_ = nullptr;

TEST_F(SmokeSweepTest, EveryCellIsCompleteInItsFolder) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  EXPECT_THAT(first_->err, HasSubstr("sweep: 4/4 cells done (0 skipped), 0 failed, 0 left (0 running)"));
  for (const char* cell : kCells) {
    const std::string dir = SweepDir() + "/" + cell;
    const nlohmann::json r = Json(dir + "/results.json");
    EXPECT_EQ(r["seed"].get<int>(), cell[std::strlen(cell) - 1] - '0') << cell;
    EXPECT_EQ(r["runs"].size(), 2u) << cell;
    EXPECT_TRUE(std::regex_match(r["output_digest"].get<std::string>(), std::regex("[0-9a-f]{16}"))) << cell;
    EXPECT_EQ(Json(dir + "/cell.json")["args"][0], "course");
    EXPECT_TRUE(fs::is_regular_file(dir + "/report.html")) << cell;
    EXPECT_TRUE(fs::is_regular_file(dir + "/course.stdout.txt")) << cell;
    for (const auto& e : fs::directory_iterator(fs::path(dir).parent_path())) {
      EXPECT_NE(e.path().filename().string()[0], '.') << "left behind: " << e.path();
    }
  }
  // The two modes behave differently: different onboard output.
  EXPECT_NE(Json(SweepDir() + "/" + kCells[0] + "/results.json")["output_digest"],
            Json(SweepDir() + "/" + kCells[2] + "/results.json")["output_digest"]);
}

TEST_F(SmokeSweepTest, SummaryHoldsStatisticsAndExpectations) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  const nlohmann::json s = Json(SweepDir() + "/summary.json");
  EXPECT_EQ(s["cells"]["complete"].get<int>(), 4);
  ASSERT_EQ(s["groups"].size(), 2u);
  for (const nlohmann::json& g : s["groups"]) {
    EXPECT_EQ(g["reached_goal_rate"]["value"].get<double>(), 1.0) << g.dump();
    for (const nlohmann::json& run : g["runs"]) {
      const double iqm = run["time_s"]["iqm"].get<double>();
      EXPECT_GT(iqm, 10.0) << g.dump();
      EXPECT_LT(iqm, 180.0) << g.dump();
      EXPECT_LE(run["time_s"]["ci_lower"].get<double>(), iqm);
      EXPECT_GE(run["time_s"]["ci_upper"].get<double>(), iqm);
    }
    std::printf("%s: run times IQM %.1f / %.1f s, run 2 / run 1 %.2f [%.2f, %.2f]\n",
                g["mode"].get<std::string>().c_str(), g["runs"][0]["time_s"]["iqm"].get<double>(),
                g["runs"][1]["time_s"]["iqm"].get<double>(), g["last_over_first"]["iqm"].get<double>(),
                g["last_over_first"]["ci_lower"].get<double>(), g["last_over_first"]["ci_upper"].get<double>());
  }
  ASSERT_EQ(s["comparisons"].size(), 2u);  // learn vs geometry, runs 1 and 2
  EXPECT_EQ(s["comparisons"][1]["paired_seeds"].get<int>(), 2);
  for (const nlohmann::json& e : s["expectations"]) EXPECT_TRUE(e["passed"].get<bool>()) << e["message"];
  const std::string junit = ReadFileToString(SweepDir() + "/junit.xml");
  EXPECT_THAT(junit, HasSubstr("tests=\"" + std::to_string(s["expectations"].size()) + "\" failures=\"0\" errors=\"0\""));
  const std::string html = ReadFileToString(SweepDir() + "/summary.html");
  for (const char* cell : kCells) EXPECT_THAT(html, HasSubstr(std::string("href=\"") + cell + "/report.html\""));
  const std::string csv = ReadFileToString(SweepDir() + "/summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 2 modes x 2 runs
}

TEST_F(SmokeSweepTest, ASecondSweepRunsNothingAndWritesTheSameBytes) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  std::vector<std::string> before;
  for (const char* f : kSummaryFiles) before.push_back(ReadFileToString(SweepDir() + "/" + f));
  const ProgramRun again = Sweep("experiments/smoke.yaml", SweepDir(), lagr::test_support::FreshDir("smoke_again"));
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("sweep: 4/4 cells done (4 skipped), 0 failed, 0 left"));
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(ReadFileToString(SweepDir() + "/" + kSummaryFiles[i]), before[i]) << kSummaryFiles[i];
  }
  EXPECT_EQ(again.out, first_->out);
}

TEST_F(SmokeSweepTest, AFailedExpectationExitsThreeNamingTheMeasuredValue) {
  ASSERT_EQ(first_->exit_status, 0) << first_->err;
  // The same cells (copied), with an expectation no robot meets: run 2 in a hundredth of run 1's time.
  const std::string dir = lagr::test_support::FreshDir("smoke_strict");
  fs::create_directories(dir + "/out");
  fs::copy(SweepDir() + "/cells", dir + "/out/cells", fs::copy_options::recursive);
  std::string text = ReadFileToString(lagr::test_support::SourceDir() + "/experiments/smoke.yaml");
  text += "  - {world: quick, mode: learn, metric: run2_over_run1, at_most: 0.01, on: ci_upper}\n";
  std::ofstream(dir + "/strict.yaml") << text;
  const ProgramRun r = Sweep(dir + "/strict.yaml", dir + "/out", dir);
  EXPECT_EQ(r.exit_status, 3) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("4 skipped"));
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(expect quick/learn: run2_over_run1 \(ci_upper\) <= 0\.01: measured [0-9.]+ \(IQM [0-9.]+, )"
                        R"(95 % CI \[[0-9.]+, [0-9.]+\], n = 2\): FAILED)")))
      << r.out;
  const std::string junit = ReadFileToString(dir + "/out/junit.xml");
  EXPECT_THAT(junit, HasSubstr("failures=\"1\" errors=\"0\""));
  EXPECT_THAT(junit, HasSubstr("<failure type=\"expectation\" message=\"quick/learn: run2_over_run1 (ci_upper) &lt;= 0.01"));
}

}  // namespace
}  // namespace lagr::tools
