// The default course, worlds/barrier.yaml (after the paper's Test 7), through
// the whole stack — Bullet, OSMesa cameras, SGBM stereo, the learner, OMPL —
// in the three modes (automated course tests):
//  - learn, three runs: every run reaches the goal, and run 3 takes at most
//    half of run 1's time (runs 2 and 3 should take the road the robot saw
//    over the barrier, run 1 having gone through the bushes), and at most
//    1.25 x the oracle's time;
//  - geometry (the baseline: stereo only, no memory between runs), two runs:
//    no such improvement, since each run starts as ignorant as the first (a
//    third run would only repeat the second's conditions);
//  - oracle (plans on the true map), one run: the fastest of all.
// Minutes of wall time: the suite is labelled `long`.
#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

class BarrierCourseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    results_ = new std::map<std::string, CourseResults>;
    for (const auto& [mode, runs] : {std::pair{"oracle", 1}, std::pair{"learn", 3}, std::pair{"geometry", 2}}) {
      CourseRunOptions o;
      o.world = "barrier";
      o.mode = onboard::ParseOnboardMode(mode);
      o.runs = runs;
      o.out_dir = ::testing::TempDir() + "/barrier_" + mode;
      o.progress = false;
      o.write_report = false;
      (*results_)[mode] = RunCourse(o).results;
    }
  }
  static void TearDownTestSuite() { delete results_; }

  static const CourseResults& Of(const std::string& mode) { return results_->at(mode); }
  static std::string Times(const CourseResults& r) {
    std::string s;
    for (const RunResult& run : r.runs) {
      s += fmt::format(" run {}: {} {:.1f} s, {:.1f} m, {} hits;", run.run, run.reached_goal ? "goal" : "NOT at goal",
                       run.time_s, run.path_length_m, run.bumper_hits);
    }
    return r.mode + s;
  }

  static std::map<std::string, CourseResults>* results_;
};
std::map<std::string, CourseResults>* BarrierCourseTest::results_ = nullptr;

TEST_F(BarrierCourseTest, LearnModeReachesTheGoalInEveryRun) {
  const CourseResults& learn = Of("learn");
  ASSERT_EQ(learn.runs.size(), 3u);
  for (const RunResult& run : learn.runs) EXPECT_TRUE(run.reached_goal) << Times(learn);
}

TEST_F(BarrierCourseTest, LearnRunThreeTakesAtMostHalfOfRunOne) {
  const CourseResults& learn = Of("learn");
  ASSERT_EQ(learn.runs.size(), 3u);
  EXPECT_LE(learn.runs[2].time_s, 0.5 * learn.runs[0].time_s) << Times(learn);
}

TEST_F(BarrierCourseTest, LearnRunThreeIsWithinAQuarterOfTheOracle) {
  const CourseResults& learn = Of("learn");
  const CourseResults& oracle = Of("oracle");
  ASSERT_EQ(learn.runs.size(), 3u);
  ASSERT_TRUE(oracle.runs.at(0).reached_goal) << Times(oracle);
  EXPECT_LE(learn.runs[2].time_s, 1.25 * oracle.runs[0].time_s) << Times(learn) << "\n" << Times(oracle);
}

TEST_F(BarrierCourseTest, GeometryModeShowsNoSuchImprovement) {
  const CourseResults& geometry = Of("geometry");
  const CourseResults& learn = Of("learn");
  ASSERT_EQ(geometry.runs.size(), 2u);
  EXPECT_GT(geometry.runs[1].time_s, 0.5 * geometry.runs[0].time_s) << Times(geometry);
  // And the learner's run 3 is at least twice as fast as the baseline's last run.
  EXPECT_LE(2.0 * learn.runs.at(2).time_s, geometry.runs[1].time_s) << Times(learn) << "\n" << Times(geometry);
}

TEST_F(BarrierCourseTest, OracleIsFastest) {
  const double oracle_s = Of("oracle").runs.at(0).time_s;
  for (const char* mode : {"learn", "geometry"}) {
    for (const RunResult& run : Of(mode).runs) {
      EXPECT_LE(oracle_s, run.time_s) << "oracle " << oracle_s << " s vs " << Times(Of(mode));
    }
  }
}

}  // namespace
}  // namespace lagr::tools
