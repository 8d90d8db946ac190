// CourseRunOptions::Validate: each bad option is a ConfigError naming it and
// its value (what `lagr course` prints before exiting non-zero).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/course/course_runner.h"
#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

// The message of Validate's ConfigError, or "" when the options are valid.
std::string ErrorOf(const CourseRunOptions& o) {
  try {
    o.Validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

CourseRunOptions With(void (*edit)(CourseRunOptions&)) {
  CourseRunOptions o;
  edit(o);
  return o;
}

using ::testing::HasSubstr;

TEST(CourseRunOptionsTest, DefaultsAreValid) { EXPECT_EQ(ErrorOf({}), ""); }
TEST(CourseRunOptionsTest, ZeroRuns) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) { o.runs = 0; })), HasSubstr("--runs (0)"));
}
TEST(CourseRunOptionsTest, NoStereoRunBeyondTheRuns) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) { o.no_stereo_runs = {4}; })), HasSubstr("--no-stereo: run 4"));
}
TEST(CourseRunOptionsTest, NegativeSnapshotPeriod) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) { o.snapshot_period_s = -1; })), HasSubstr("--snapshots (-1)"));
}
TEST(CourseRunOptionsTest, ZeroRenderThreads) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) { o.render_threads = 0; })), HasSubstr("--render-threads (0)"));
}
TEST(CourseRunOptionsTest, TooManyRenderThreads) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) { o.render_threads = 17; })), HasSubstr("--render-threads (17)"));
}
TEST(CourseRunOptionsTest, SixteenRenderThreadsAreValid) {
  EXPECT_EQ(ErrorOf(With([](CourseRunOptions& o) { o.render_threads = 16; })), "");
}
TEST(CourseRunOptionsTest, UnknownStereoMode) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) { o.stereo_mode = "lidar"; })), HasSubstr("--stereo 'lidar'"));
}

TEST(CourseRunOptionsTest, ModelsNeedAModeThatRunsTheLearner) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) {
                o.models_path = "a.lagrmem";
                o.mode = onboard::ParseOnboardMode("memory");
              })),
              HasSubstr("--models: mode memory (memory) runs no learner"));
  EXPECT_EQ(ErrorOf(With([](CourseRunOptions& o) {
              o.models_path = "a.lagrmem";
              o.mode = onboard::ParseOnboardMode("learn-no-appearance");
            })),
            "")
      << "far classification runs the learner";
}
TEST(CourseRunOptionsTest, ModelsAndAnExistingMemoryFileExcludeEachOther) {
  EXPECT_THAT(ErrorOf(With([](CourseRunOptions& o) {
                o.models_path = "a.lagrmem";
                o.memory_path = LAGR_SOURCE_DIR "/planner/planner.yaml";  // any file that exists
              })),
              HasSubstr("--models a.lagrmem and an existing --memory"));
  EXPECT_EQ(ErrorOf(With([](CourseRunOptions& o) {
              o.models_path = "a.lagrmem";
              o.memory_path = "/nonexistent/new.lagrmem";  // written after every run, never read
            })),
            "");
}

}  // namespace
}  // namespace lagr::tools
