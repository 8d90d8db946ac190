// Running cells with the real `lagr` program: a cell whose course refuses its
// arguments, and one that runs past its timeout, are recorded as failed with
// the course's stderr and no partial output, and tried again on the next
// sweep; complete cells are skipped; results made with other arguments are
// refused; a success replaces a failed attempt whole.
#include "tools/sweep/cell_scheduler.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/sweep/cell_folder.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

Experiment OneCell(const std::string& mode, int runs) {
  Experiment x;
  x.name = "one";
  x.worlds = {{"quick", "quick"}};
  x.modes = {{mode, {1}}};
  x.runs = runs;
  return x;
}

CellRunOptions Options(double timeout_s) {
  CellRunOptions o;
  o.lagr_program = lagr::test_support::BinaryDir() + "/bin/lagr";
  o.timeout_s = timeout_s;
  o.progress = false;
  return o;
}

// Entries of the cell's parent folder: the cell's own and no temporary left.
std::vector<std::string> Siblings(const std::string& dir, const SweepCell& cell) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / cell.dir / "..")) names.push_back(e.path().filename());
  return names;
}

nlohmann::json FailedJson(const std::string& dir, const SweepCell& cell) {
  return nlohmann::json::parse(ReadFileToString(dir + "/" + cell.dir + "/failed.json"));
}

TEST(CellSchedulerTest, ACellTheCourseRefusesIsRecordedAndRetried) {
  const std::string dir = lagr::test_support::FreshDir("scheduler_refused");
  const std::vector<SweepCell> cells = ExpandCells(OneCell("no-such-mode", 1));
  CellRunReport r = RunCells(dir, cells, Options(120));
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(ReadCellState(dir, cells[0]), CellState::kFailed);
  const nlohmann::json f = FailedJson(dir, cells[0]);
  EXPECT_NE(f["exit_status"].get<int>(), 0);
  EXPECT_FALSE(f["timed_out"].get<bool>());
  EXPECT_THAT(f["stderr_tail"].get<std::string>(), HasSubstr("no-such-mode")) << f.dump(2);
  EXPECT_EQ(f["args"], nlohmann::json(cells[0].course_args));
  EXPECT_THAT(Siblings(dir, cells[0]), ::testing::ElementsAre("seed-1"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/" + cells[0].dir), fs::directory_iterator()), 1);
  r = RunCells(dir, cells, Options(120));  // failed cells are tried again
  EXPECT_EQ(r.skipped, 0);
  EXPECT_EQ(r.failed, 1);
}

TEST(CellSchedulerTest, ACellPastItsTimeoutIsKilledAndLeavesNoPartialOutput) {
  const std::string dir = lagr::test_support::FreshDir("scheduler_timeout");
  const std::vector<SweepCell> cells = ExpandCells(OneCell("learn", 1));
  const CellRunReport r = RunCells(dir, cells, Options(1.5));
  EXPECT_EQ(r.failed, 1);
  const nlohmann::json f = FailedJson(dir, cells[0]);
  EXPECT_TRUE(f["timed_out"].get<bool>());
  EXPECT_EQ(f["signal"].get<int>(), 9);
  EXPECT_THAT(f["reason"].get<std::string>(), HasSubstr("timed out after"));
  EXPECT_GE(f["wall_s"].get<double>(), 1.5);
  EXPECT_LT(f["wall_s"].get<double>(), 20.0);
  EXPECT_FALSE(fs::exists(dir + "/" + cells[0].dir + "/results.json"));
  EXPECT_THAT(Siblings(dir, cells[0]), ::testing::ElementsAre("seed-1"));
}

TEST(CellSchedulerTest, CompleteCellsAreSkippedAndOtherArgumentsRefused) {
  const std::string dir = lagr::test_support::FreshDir("scheduler_skip");
  const std::vector<SweepCell> cells = ExpandCells(OneCell("learn", 2));
  // A failed attempt, then a success that replaces it whole.
  CellFailure failure;
  failure.reason = "exit status 1";
  RecordCellFailure(dir, cells[0], failure, "");
  const std::string tmp = MakeTemporaryCellFolder(dir, cells[0]);
  WriteFileAtomically(tmp + "/results.json", std::string_view("{}"));
  PublishCellFolder(dir, cells[0], tmp);
  EXPECT_EQ(ReadCellState(dir, cells[0]), CellState::kComplete);
  EXPECT_FALSE(fs::exists(dir + "/" + cells[0].dir + "/failed.json"));
  EXPECT_THAT(Siblings(dir, cells[0]), ::testing::ElementsAre("seed-1"));

  const CellRunReport r = RunCells(dir, cells, Options(1.0));  // would time out if it ran
  EXPECT_EQ(r.skipped, 1);
  EXPECT_EQ(r.done + r.failed, 0);

  const std::vector<SweepCell> three_runs = ExpandCells(OneCell("learn", 3));
  EXPECT_EQ(ReadCellState(dir, three_runs[0]), CellState::kStale);
  try {
    RunCells(dir, three_runs, Options(1.0));
    FAIL() << "stale results were not refused";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cells/quick/learn/seed-1: holds results made with other arguments"));
  }
}

// A cell whose models' source cell failed cannot run: it is recorded as failed
// naming the source, without starting a course.
TEST(CellSchedulerTest, ACellWhoseModelsSourceFailedIsRecordedAsFailed) {
  const std::string dir = lagr::test_support::FreshDir("scheduler_source_failed");
  Experiment x;
  x.worlds = {{"quick", "quick"}, {"flat", "flat"}};
  x.modes = {{"source", {1}, "no-such-mode"}, {"carried", {1}, "learn", ModelsSource{"quick", "source"}}};
  x.runs = 1;
  const std::vector<SweepCell> cells = ExpandCells(x);
  ASSERT_EQ(cells.size(), 3u);
  ASSERT_EQ(cells[2].dir, "cells/flat/carried/seed-1");
  CellRunOptions o = Options(120);
  o.jobs = 2;
  const CellRunReport r = RunCells(dir, cells, o);
  EXPECT_EQ(r.failed, 3);
  const nlohmann::json f = FailedJson(dir, cells[2]);
  EXPECT_EQ(f["reason"].get<std::string>(),
            "its models' source cell cells/quick/source/seed-1 is not complete (it needs results.json and memory.lagrmem)")
      << f.dump(2);
  EXPECT_EQ(f["stderr_tail"].get<std::string>(), "");
}

TEST(CellSchedulerTest, TailOfFileKeepsTheLastLines) {
  const std::string dir = lagr::test_support::FreshDir("scheduler_tail");
  std::string text;
  for (int i = 1; i <= 100; ++i) text += "line " + std::to_string(i) + "\n";
  WriteFileAtomically(dir + "/t.txt", std::string_view(text));
  EXPECT_EQ(TailOfFile(dir + "/t.txt", 2), "line 99\nline 100\n");
  EXPECT_EQ(TailOfFile(dir + "/none.txt", 2), "");
  EXPECT_EQ(LastLinesOf("a\nb\n\nc\n", 2), "b | c");
  EXPECT_EQ(LastLinesOf("only", 2), "only");
  EXPECT_EQ(LastLinesOf("", 2), "");
}

}  // namespace
}  // namespace lagr::tools
