// The three worlds of terrain that is not flat -- worlds/ridge.yaml (a grass
// ridge with 35-degree faces), worlds/ford.yaml (a ditch crossed at a ford),
// worlds/hills.yaml (grades up to about 20 degrees, nothing lethal) --
// through the whole stack (Bullet, OSMesa cameras, SGBM stereo, the learner,
// OMPL), each in learn mode and in geometry mode (the baseline: stereo only,
// no memory between runs), three runs each:
//  - every learn run reaches the goal;
//  - no run of either mode tips over;
//  - learn run 3 is faster than geometry run 3 (what the learner kept from
//    runs 1 and 2 -- its models, its map of the course -- must pay).
// Minutes of wall time: the suite is labelled `long`.
#include <map>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

class ReliefCourseTest : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    for (const char* world : {"ridge", "ford", "hills"}) {
      for (const char* mode : {"learn", "geometry"}) {
        CourseRunOptions o;
        o.world = world;
        o.mode = onboard::ParseOnboardMode(mode);
        o.runs = 3;
        o.out_dir = ::testing::TempDir() + fmt::format("/relief_{}_{}", world, mode);
        o.progress = false;
        o.write_report = false;
        const CourseResults& r = results_[{world, mode}] = RunCourse(o).results;
        fmt::print("[ figures  ] {}\n", Runs(r));
      }
    }
  }
  static void TearDownTestSuite() { results_.clear(); }

  static const CourseResults& Of(const std::string& world, const std::string& mode) {
    return results_.at({world, mode});
  }
  static std::string Runs(const CourseResults& r) {
    std::string s = r.world + " " + r.mode + ":";
    for (const RunResult& run : r.runs) {
      s += fmt::format(" run {}: {} {:.1f} s ({:.0f} s wall), {:.1f} m, {} stalls, max roll {:.1f} pitch {:.1f} deg{};",
                       run.run, run.reached_goal ? "goal" : "NOT at goal", run.time_s, run.wall_s, run.path_length_m,
                       run.stalls, run.max_roll_deg, run.max_pitch_deg, run.tipped ? ", TIPPED" : "");
    }
    return s;
  }

  // The six courses, run once for the suite's cases.
  static inline std::map<std::pair<std::string, std::string>, CourseResults> results_;
};

TEST_P(ReliefCourseTest, EveryLearnRunReachesTheGoal) {
  const CourseResults& learn = Of(GetParam(), "learn");
  ASSERT_EQ(learn.runs.size(), 3u);
  for (const RunResult& run : learn.runs) EXPECT_TRUE(run.reached_goal) << Runs(learn);
}

TEST_P(ReliefCourseTest, NoRunTips) {
  for (const char* mode : {"learn", "geometry"}) {
    const CourseResults& r = Of(GetParam(), mode);
    ASSERT_EQ(r.runs.size(), 3u);
    for (const RunResult& run : r.runs) EXPECT_FALSE(run.tipped) << Runs(r);
  }
}

TEST_P(ReliefCourseTest, LearnRunThreeBeatsGeometryRunThree) {
  const CourseResults& learn = Of(GetParam(), "learn");
  const CourseResults& geometry = Of(GetParam(), "geometry");
  ASSERT_EQ(learn.runs.size(), 3u);
  ASSERT_EQ(geometry.runs.size(), 3u);
  ASSERT_TRUE(learn.runs[2].reached_goal) << Runs(learn);
  EXPECT_LT(learn.runs[2].time_s, geometry.runs[2].time_s) << Runs(learn) << "\n" << Runs(geometry);
}

INSTANTIATE_TEST_SUITE_P(Worlds, ReliefCourseTest, ::testing::Values("ridge", "ford", "hills"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace lagr::tools
