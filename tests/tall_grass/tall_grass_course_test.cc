// worlds/tall-grass.yaml through the whole stack — Bullet, OSMesa cameras,
// SGBM stereo, the learner, OMPL — in learn mode, three runs. Stereo sees the
// 6 m band of tall grass across the straight line as an obstacle (it stands
// 0.9 m high); it is passable, and the brush walls either side make the way
// round more than twice as long (about 85 m against 40 m). A learning system
// should find out by driving into it (Shneier et al. §2, §3.1 step 4: "by
// interacting with it, either by driving over it or generating a bumper hit"),
// here through learn mode's probing of sensed-only obstacles
// (planner/planning/cost_map.h), and take the shortcut in later runs:
//  - every run reaches the goal;
//  - runs 2 and 3 drive through the grass (path under 75 m);
//  - run 3 takes at most half of run 1's time.
// Minutes of wall time: the suite is labelled `long`.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

// Through the band the course is 40 m (measured: 42 m straight through, 64 m
// through with detours round cells where the drag stopped the vehicle); round
// the south end of the brush it is 85 m or more (measured 86-114 m).
constexpr double kThroughTheGrassMaxPathM = 75.0;

class TallGrassCourseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    CourseRunOptions o;
    o.world = "tall-grass";
    o.mode = onboard::LearnMode();
    o.runs = 3;
    o.out_dir = ::testing::TempDir() + "/tall_grass_learn";
    o.progress = false;
    o.write_report = false;
    results_ = new CourseResults(RunCourse(o).results);
  }
  static void TearDownTestSuite() { delete results_; }

  static std::string Runs() {
    std::string s = "learn:";
    for (const RunResult& run : results_->runs) {
      s += fmt::format(" run {}: {} {:.1f} s, {:.1f} m, {} hits;", run.run, run.reached_goal ? "goal" : "NOT at goal",
                       run.time_s, run.path_length_m, run.bumper_hits);
    }
    return s;
  }

  static CourseResults* results_;
};
CourseResults* TallGrassCourseTest::results_ = nullptr;

TEST_F(TallGrassCourseTest, EveryRunReachesTheGoal) {
  ASSERT_EQ(results_->runs.size(), 3u);
  for (const RunResult& run : results_->runs) EXPECT_TRUE(run.reached_goal) << Runs();
}

TEST_F(TallGrassCourseTest, RunsTwoAndThreeDriveThroughTheGrass) {
  ASSERT_EQ(results_->runs.size(), 3u);
  for (int i : {1, 2}) EXPECT_LT(results_->runs[i].path_length_m, kThroughTheGrassMaxPathM) << Runs();
}

TEST_F(TallGrassCourseTest, RunThreeTakesAtMostHalfOfRunOne) {
  ASSERT_EQ(results_->runs.size(), 3u);
  EXPECT_LE(results_->runs[2].time_s, 0.5 * results_->runs[0].time_s) << Runs();
}

}  // namespace
}  // namespace lagr::tools
