// Nothing lost when a course is killed: real `lagr course` processes on
// worlds/quick.yaml killed with SIGKILL during run 1, between runs and during
// run 2 (moments chosen from their progress lines and files, not from sleeps),
// then each aftermath checked: the memory file loads and holds the runs that
// completed, no output is partial under its final name, the partial robot log
// replays its completed runs exactly, and a course resumed from the memory
// file learns on from there. And two courses on one memory file: the second
// is refused (exit 2, naming the file) while the first holds it.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/world_model/memory_file.h"
#include "tests/support/background_program.h"
#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"
#include "tools/common/data_dir.h"
#include "tools/common/file_lock.h"
#include "vehicle/onboard/onboard_stack.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using test_support::BackgroundProgram;
using test_support::LagrProgram;
using test_support::RunLagr;
using ::testing::HasSubstr;

constexpr double kTimeoutS = 600.0;  // wall time for any one moment to come (the machine may be loaded)

std::string FreshDir(const std::string& name) { return test_support::FreshDir("course_kill_test/" + name); }

std::string CourseCommand(const std::string& dir, int runs) {
  return LagrProgram() + " course quick --runs " + std::to_string(runs) + " --out '" + dir + "/out' --memory '" + dir +
         "/memory.lagrmem' --record --trace --snapshots 5";
}

planner::CourseMemory LoadMemory(const std::string& path) {
  const onboard::OnboardConfig config =
      onboard::OnboardConfig::Load(DataPath("vehicle/lagr.yaml"), DataPath("planner/planner.yaml"));
  return planner::LoadMemoryFile(path, config.planner.world_model);
}

// True once stderr holds a progress line of `run` at or past 10 s.
bool InRun(const BackgroundProgram& p, int run) {
  return std::regex_search(p.err(), std::regex("run " + std::to_string(run) + "/\\d+  t = +[1-9][0-9]\\.[0-9] s"));
}

// Every file under a final output name is whole: the JSON parses, the CSV ends
// with its last line, each PNG ends with its IEND chunk; the log is absent
// (the course did not finish) and nothing is half-written under a final name.
void ExpectNoPartialOutputs(const std::string& out_dir) {
  EXPECT_FALSE(fs::exists(out_dir + "/results.json")) << "written only when the course ends";
  EXPECT_FALSE(fs::exists(out_dir + "/results.csv"));
  EXPECT_FALSE(fs::exists(out_dir + "/report.html"));
  EXPECT_FALSE(fs::exists(out_dir + "/robot_log.db")) << "renamed into place only when complete";
  if (fs::exists(out_dir + "/trace.csv")) {
    const std::string trace = ReadFileToString(out_dir + "/trace.csv");
    EXPECT_TRUE(trace.rfind("run,t_s,", 0) == 0) << trace.substr(0, 80);
    EXPECT_EQ(trace.back(), '\n');
  }
  int pngs = 0;
  if (fs::exists(out_dir + "/snapshots")) {
    for (const auto& e : fs::directory_iterator(out_dir + "/snapshots")) {
      const std::string name = e.path().filename().string();
      if (name.find(".tmp.") != std::string::npos) continue;  // a temporary name, never a final one
      ASSERT_EQ(e.path().extension(), ".png") << name;
      const std::string png = ReadFileToString(e.path().string());
      ASSERT_GE(png.size(), 12u) << name;
      EXPECT_EQ(png.substr(1, 3), "PNG") << name;
      EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND") << name << ": a cut PNG";
      ++pngs;
    }
  }
  std::printf("  %s: %d whole snapshot images, trace %s\n", out_dir.c_str(), pngs,
              fs::exists(out_dir + "/trace.csv") ? "whole" : "absent");
}

int RunsInTrace(const std::string& path) {
  if (!fs::exists(path)) return 0;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  int last = 0;
  while (std::getline(in, line)) last = std::stoi(line.substr(0, line.find(',')));
  return last;
}

TEST(CourseKillTest, KilledDuringRun1LeavesNoMemoryAndNoPartialOutput) {
  const std::string dir = FreshDir("during_run1");
  BackgroundProgram course(CourseCommand(dir, 2), dir + "/course");
  ASSERT_TRUE(course.WaitUntil([&] { return InRun(course, 1); }, kTimeoutS)) << course.err();
  course.Kill(SIGKILL);
  ASSERT_EQ(course.Wait(), -SIGKILL) << course.err();
  EXPECT_FALSE(fs::exists(dir + "/memory.lagrmem")) << "no run completed, so no memory was saved";
  ExpectNoPartialOutputs(dir + "/out");
  EXPECT_EQ(RunsInTrace(dir + "/out/trace.csv"), 0);
  // The partial log reads back, and says that no run completed.
  ASSERT_TRUE(fs::exists(dir + "/out/robot_log.db.partial"));
  const auto replay = RunLagr("replay '" + dir + "/out/robot_log.db.partial' --out '" + dir + "/replay'", dir + "/rp");
  EXPECT_EQ(replay.exit_status, 2) << replay.out << replay.err;
  EXPECT_THAT(replay.err, HasSubstr("an unfinished log (its course stopped before run 1 ended)")) << replay.err;
}

TEST(CourseKillTest, KilledBetweenRunsKeepsRun1AndResumes) {
  const std::string dir = FreshDir("between_runs");
  const std::string memory = dir + "/memory.lagrmem";
  BackgroundProgram course(CourseCommand(dir, 2), dir + "/course");
  // The memory file appears when run 1 has ended: kill right then, as run 2 begins.
  ASSERT_TRUE(course.WaitUntil([&] { return fs::exists(memory); }, kTimeoutS)) << course.err();
  course.Kill(SIGKILL);
  ASSERT_EQ(course.Wait(), -SIGKILL) << course.err();
  EXPECT_THAT(course.err(), HasSubstr("run 1/2: reached the goal"));
  const planner::CourseMemory m = LoadMemory(memory);
  EXPECT_EQ(m.driven_paths.size(), 1u) << "the memory holds run 1";
  EXPECT_TRUE(m.world_model.has_value());
  EXPECT_FALSE(m.sections.empty()) << "the learner's models";
  ExpectNoPartialOutputs(dir + "/out");
  EXPECT_EQ(RunsInTrace(dir + "/out/trace.csv"), 1) << "the trace is rewritten whole after each run";

  // Resume: one more run from the memory file learns on from run 1.
  const auto resumed = RunLagr("course quick --runs 1 --out '" + dir + "/resumed' --memory '" + memory +
                                   "' --quiet --no-report",
                               dir + "/resume");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.out << resumed.err;
  const nlohmann::json results = nlohmann::json::parse(ReadFileToString(dir + "/resumed/results.json"));
  std::printf("  resumed run: start_models %d, reached %d in %.3f s\n", results["start_models"].get<int>(),
              results["runs"][0]["reached_goal"].get<bool>() ? 1 : 0, results["runs"][0]["time_s"].get<double>());
  EXPECT_GT(results["start_models"].get<int>(), 0) << "run 1's models were loaded";
  EXPECT_TRUE(results["runs"][0]["reached_goal"].get<bool>());
  EXPECT_EQ(LoadMemory(memory).driven_paths.size(), 2u) << "the resumed run was added to the memory";
}

TEST(CourseKillTest, KilledDuringRun2KeepsRun1AndItsLogReplays) {
  const std::string dir = FreshDir("during_run2");
  const std::string memory = dir + "/memory.lagrmem";
  BackgroundProgram course(CourseCommand(dir, 2), dir + "/course");
  ASSERT_TRUE(course.WaitUntil([&] { return InRun(course, 2); }, kTimeoutS)) << course.err();
  course.Kill(SIGKILL);
  ASSERT_EQ(course.Wait(), -SIGKILL) << course.err();
  EXPECT_EQ(LoadMemory(memory).driven_paths.size(), 1u);
  ExpectNoPartialOutputs(dir + "/out");
  EXPECT_EQ(RunsInTrace(dir + "/out/trace.csv"), 1);
  // The partial log replays run 1 exactly: the digest the live run committed at run 1's end.
  const auto replay = RunLagr("replay '" + dir + "/out/robot_log.db.partial' --out '" + dir + "/replay'", dir + "/rp");
  EXPECT_EQ(replay.exit_status, 0) << replay.out << replay.err;
  EXPECT_THAT(replay.out, HasSubstr("an unfinished log (its course was stopped): replayed its 1 completed runs"));
  EXPECT_THAT(replay.out, HasSubstr("identical to the live run"));
  std::printf("  %s", replay.out.c_str());
}

TEST(CourseKillTest, ASecondCourseOnTheSameMemoryFileIsRefused) {
  const std::string dir = FreshDir("two_courses");
  const std::string memory = dir + "/memory.lagrmem";
  BackgroundProgram first(LagrProgram() + " course quick --runs 1 --out '" + dir + "/first' --memory '" + memory +
                              "' --no-report",
                          dir + "/first_run");
  ASSERT_TRUE(first.WaitUntil([&] { return InRun(first, 1); }, kTimeoutS)) << first.err();
  const auto second =
      RunLagr("course quick --runs 1 --out '" + dir + "/second' --memory '" + memory + "' --quiet", dir + "/second_run");
  EXPECT_EQ(second.exit_status, 2) << second.out << second.err;
  EXPECT_EQ(second.err, "lagr: " + memory + ": memory file in use by another lagr course (it holds the lock on " +
                            memory + ".lock); wait for it to finish or give another --memory\n");
  EXPECT_FALSE(fs::exists(dir + "/second/results.json"));
  EXPECT_TRUE(first.running()) << "the first course is not disturbed";
  EXPECT_FALSE(FileLock::TryLock(memory).has_value());
  // The kernel drops the lock with its holder, even one killed.
  first.Kill(SIGKILL);
  first.Wait();
  EXPECT_TRUE(FileLock::TryLock(memory).has_value());
}

}  // namespace
}  // namespace lagr::tools
