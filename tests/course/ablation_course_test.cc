// The learning components as switches, end to end on worlds/quick.yaml
// (vehicle/onboard/learning_components.h), kept short: two runs where runs
// are compared, one where one is enough.
//  - `memory` is `geometry` plus the world model kept across runs, so run 1 of
//    the two is the same run (the same output digest after it, the same time
//    and path) and they part from run 2 on;
//  - `learn-no-probing` runs the learner with probe cost 0 at every control
//    tick, and its log replays exactly with its components;
//  - `--models`: its memory's models start a course on another world (flat,
//    40 x 40 m against quick's 50 x 40 m) with that many models, an empty
//    world model, and a log that replays from the same models only.
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/course/course_runner.h"
#include "tools/replay/replay.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

// The largest and smallest probe cost per metre the navigator planned with.
class ProbeCostWatcher : public CourseObserver {
 public:
  void OnControlTick(const ControlTickView& v) override {
    const double c = v.stack->navigator()->options().cost_map.probe_cost;
    max_ = std::max(max_, c);
    ++ticks_;
  }
  double max() const { return max_; }
  int ticks() const { return ticks_; }

 private:
  double max_ = -1.0;
  int ticks_ = 0;
};

CourseRunOptions Quick(const std::string& mode, int runs, const std::string& dir) {
  CourseRunOptions o;
  o.world = "quick";
  o.mode = onboard::ParseOnboardMode(mode);
  o.runs = runs;
  o.out_dir = dir;
  o.progress = false;
  o.write_report = false;
  fs::remove_all(dir);
  return o;
}

std::string Runs(const CourseResults& r) {
  std::string s = r.mode + ":";
  for (const RunResult& run : r.runs)
    s += fmt::format(" run {} {:.3f} s {:.3f} m digest {};", run.run, run.time_s, run.path_length_m, run.output_digest);
  return s;
}

class AblationCourseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(::testing::TempDir() + "/ablation_course");
    fs::create_directories(*dir_);
    CourseRunOptions g = Quick("geometry", 2, *dir_ + "/geometry");
    g.memory_path = *dir_ + "/geometry/memory.lagrmem";  // saved, never loaded (the folder is new)
    geometry_ = new CourseResults(RunCourse(g).results);
    memory_ = new CourseResults(RunCourse(Quick("memory", 2, *dir_ + "/memory")).results);
    CourseRunOptions o = Quick("learn-no-probing", 1, *dir_ + "/no_probing");
    o.record = true;
    o.memory_path = *dir_ + "/no_probing/memory.lagrmem";
    o.observers.push_back(&probe_costs_);
    no_probing_ = new CourseResults(RunCourse(o).results);
  }
  static void TearDownTestSuite() {
    delete geometry_;
    delete memory_;
    delete no_probing_;
    delete dir_;
  }

  static std::string* dir_;
  static CourseResults* geometry_;
  static CourseResults* memory_;
  static CourseResults* no_probing_;
  static ProbeCostWatcher probe_costs_;
};
std::string* AblationCourseTest::dir_ = nullptr;
CourseResults* AblationCourseTest::geometry_ = nullptr;
CourseResults* AblationCourseTest::memory_ = nullptr;
CourseResults* AblationCourseTest::no_probing_ = nullptr;
ProbeCostWatcher AblationCourseTest::probe_costs_;

TEST_F(AblationCourseTest, MemoryIsGeometryInRunOneAndPartsFromRunTwo) {
  ASSERT_EQ(geometry_->runs.size(), 2u);
  ASSERT_EQ(memory_->runs.size(), 2u);
  const RunResult &g1 = geometry_->runs[0], &m1 = memory_->runs[0];
  // The digest after run 1 covers every evidence cell, window class and
  // command of run 1: equal digests are the same run, bit for bit.
  EXPECT_EQ(m1.output_digest, g1.output_digest) << Runs(*geometry_) << "\n" << Runs(*memory_);
  EXPECT_EQ(m1.time_s, g1.time_s);
  EXPECT_EQ(m1.path_length_m, g1.path_length_m);
  EXPECT_EQ(m1.models, 0) << "memory runs no learner";
  // Run 2 starts from run 1's world model in memory, from nothing in geometry.
  EXPECT_NE(memory_->runs[1].output_digest, geometry_->runs[1].output_digest) << Runs(*memory_);
  EXPECT_NE(memory_->output_digest, geometry_->output_digest);
  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(*dir_ + "/memory/results.json"));
  EXPECT_EQ(j["mode"], "memory");
  EXPECT_EQ(j["components"]["memory"], true);
  EXPECT_EQ(j["components"]["appearance"], false);
}

TEST_F(AblationCourseTest, NoProbingLearnsWithProbeCostZero) {
  ASSERT_EQ(no_probing_->runs.size(), 1u);
  EXPECT_GT(probe_costs_.ticks(), 100);
  EXPECT_EQ(probe_costs_.max(), 0.0) << "a control tick planned with probing";
  EXPECT_GT(no_probing_->runs[0].models, 0) << "the learner ran";
  EXPECT_TRUE(no_probing_->runs[0].reached_goal) << Runs(*no_probing_);
}

TEST_F(AblationCourseTest, AnAblatedRunReplaysExactlyWithItsComponents) {
  ReplayOptions o;
  o.log_path = *dir_ + "/no_probing/robot_log.db";
  o.out_dir = *dir_ + "/no_probing/replay";
  const ReplayReport r = ReplayLog(o);
  EXPECT_TRUE(r.identical() && r.digest == no_probing_->output_digest)
      << r.command_mismatches << " of " << r.commands_compared << " commands and " << r.pose_mismatches
      << " poses differ; digest " << r.digest << ", live " << no_probing_->output_digest;
  EXPECT_EQ(r.runs, 1);
  EXPECT_GT(r.commands_compared, 500);
  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(o.out_dir + "/replay.json"));
  EXPECT_EQ(j["mode"], "learn-no-probing");
  EXPECT_EQ(j["components"], "memory,appearance,far,experience");
}

// Learn on quick, drive on flat: run 1 starts with quick's models.
TEST_F(AblationCourseTest, ModelsFromQuickStartACourseOnAnotherWorld) {
  const std::string models = *dir_ + "/no_probing/memory.lagrmem";
  CourseRunOptions o;
  o.world = "flat";
  o.runs = 1;
  o.out_dir = *dir_ + "/flat_with_models";
  o.models_path = models;
  o.record = true;
  o.progress = false;
  o.write_report = false;
  fs::remove_all(o.out_dir);
  const CourseResults r = RunCourse(o).results;
  EXPECT_EQ(r.start_models, no_probing_->runs[0].models) << "the models quick's run 1 ended with";
  EXPECT_GT(r.start_models, 0);
  EXPECT_TRUE(r.runs.at(0).reached_goal) << Runs(r);
  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(o.out_dir + "/results.json"));
  EXPECT_EQ(j["models_file"], models);
  EXPECT_EQ(j["start_models"], r.start_models);

  // The log replays from the same models, and only from them.
  ReplayOptions replay;
  replay.log_path = o.out_dir + "/robot_log.db";
  replay.out_dir = o.out_dir + "/replay";
  EXPECT_THROW(ReplayLog(replay), ConfigError) << "replayed without the models";
  replay.models_path = models;
  const ReplayReport rr = ReplayLog(replay);
  EXPECT_TRUE(rr.identical()) << rr.digest << " vs " << rr.live_digest << ", " << rr.command_mismatches
                              << " commands differ";

  // Files that hold no learner models: clear errors before any run starts.
  CourseRunOptions bad = o;
  bad.out_dir = *dir_ + "/flat_with_bad_models";
  const auto error = [&](const std::string& path) -> std::string {
    bad.models_path = path;
    try {
      RunCourse(bad);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error(*dir_ + "/geometry/memory.lagrmem"),
              ::testing::HasSubstr(*dir_ + "/geometry/memory.lagrmem: holds no learner models"));
  WriteFileAtomically(*dir_ + "/not_memory.lagrmem", std::string_view("not a memory file"));
  EXPECT_THAT(error(*dir_ + "/not_memory.lagrmem"), ::testing::HasSubstr(*dir_ + "/not_memory.lagrmem"));
}

}  // namespace
}  // namespace lagr::tools
