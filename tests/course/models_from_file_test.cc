// `lagr course --models FILE` end to end on worlds/quick.yaml: learn here,
// drive there, with "here" a previous course on the same world. A cold run 1
// saves its memory; a second course starts run 1 from that file's models. At
// its first camera tick it holds exactly the file's models (counted by
// decoding the file on its own) and a world model equal to the cold course's
// at the same tick: empty but for the geofence, since before any camera tick
// the learner's models can have told the world model nothing.
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "perception/learner/traversability_learner.h"
#include "planner/world_model/memory_file.h"
#include "tools/common/atomic_file.h"
#include "tools/common/data_dir.h"
#include "tools/common/hash.h"
#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

// The stack at the first camera tick of run 1, and whether a control tick
// came before it.
class FirstTick : public CourseObserver {
 public:
  void OnInput(int run, const RobotInput& input) override {
    if (run == 1 && !seen_ && std::holds_alternative<ControlTick>(input)) ++control_ticks_before_;
  }
  void OnCameraTick(const CameraTickView& v) override {
    if (v.run != 1 || seen_) return;
    seen_ = true;
    world_model_ = v.stack->world_model().Serialize();
    driven_paths_ = v.stack->driven_paths().size();
    models_ = v.stack->learner().library().prime_count();
  }
  bool seen_ = false;
  int control_ticks_before_ = 0;
  std::string world_model_;
  std::size_t driven_paths_ = 0;
  int models_ = 0;
};

CourseRunOptions QuickOnce(const std::string& dir) {
  CourseRunOptions o;
  o.world = "quick";
  o.runs = 1;
  o.out_dir = dir;
  o.progress = false;
  o.write_report = false;
  fs::remove_all(dir);
  return o;
}

uint64_t Digest(const std::string& bytes) {
  return Fnv1a64::Of({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()});
}

// The learner models a memory file holds, decoded without a course.
int ModelsInFile(const std::string& path) {
  const onboard::OnboardConfig config =
      onboard::OnboardConfig::Load(DataPath("vehicle/lagr.yaml"), DataPath("planner/planner.yaml"));
  const planner::CourseMemory memory = planner::LoadMemoryFile(path, config.planner.world_model);
  const auto it = memory.sections.find("perception/learner_state");  // the onboard stack's section
  if (it == memory.sections.end()) return -1;
  perception::TraversabilityLearner learner(config.perception, config.robot);
  learner.LoadModels({reinterpret_cast<const uint8_t*>(it->second.data()), it->second.size()});
  return learner.library().prime_count();
}

TEST(ModelsFromFileTest, RunOneStartsWithTheFilesModelsAndAnEmptyWorldModel) {
  const std::string dir = ::testing::TempDir() + "/models_from_file";
  fs::create_directories(dir);
  // The previous course: cold, saving its memory after run 1.
  CourseRunOptions cold = QuickOnce(dir + "/cold");
  cold.memory_path = dir + "/cold/memory.lagrmem";
  FirstTick cold_tick;
  cold.observers = {&cold_tick};
  const CourseResults a = RunCourse(cold).results;
  ASSERT_TRUE(fs::exists(cold.memory_path));
  const int n = ModelsInFile(cold.memory_path);
  std::printf("cold quick run 1: %.3f s, %d models at its end, %d in the file; %d at its first tick\n",
              a.runs.at(0).time_s, a.runs.at(0).models, n, cold_tick.models_);
  ASSERT_GT(n, 0) << "the cold run learned no model";
  EXPECT_EQ(n, a.runs.at(0).models) << "the file holds the models run 1 ended with";
  EXPECT_EQ(a.start_models, 0);

  // Learn there, drive here: the same world, from the file's models only.
  CourseRunOptions warm = QuickOnce(dir + "/warm");
  warm.models_path = cold.memory_path;
  FirstTick warm_tick;
  warm.observers = {&warm_tick};
  const CourseResults b = RunCourse(warm).results;
  std::printf("with --models: start_models %d, %d models at the first tick (%d control ticks before it), run 1 "
              "%.3f s (cold %.3f s), reached %d\n",
              b.start_models, warm_tick.models_, warm_tick.control_ticks_before_, b.runs.at(0).time_s,
              a.runs.at(0).time_s, b.runs.at(0).reached_goal ? 1 : 0);
  EXPECT_EQ(b.start_models, n);
  ASSERT_TRUE(warm_tick.seen_ && cold_tick.seen_);
  EXPECT_GE(warm_tick.models_, n) << "the first tick can only add models to the file's";
  EXPECT_LT(cold_tick.models_, n) << "the cold course had not learned all of them by its first tick";
  EXPECT_EQ(warm_tick.control_ticks_before_, cold_tick.control_ticks_before_);
  EXPECT_EQ(warm_tick.driven_paths_, 0u);
  EXPECT_TRUE(warm_tick.world_model_ == cold_tick.world_model_)
      << "the world model at the first camera tick is not the cold course's (" << Digest(warm_tick.world_model_)
      << " vs " << Digest(cold_tick.world_model_) << ")";
  EXPECT_NE(b.output_digest, a.output_digest) << "the models changed nothing";

  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(warm.out_dir + "/results.json"));
  EXPECT_EQ(j["models_file"], cold.memory_path);
  EXPECT_EQ(j["start_models"], n);
  EXPECT_EQ(j["models_digest"].get<std::string>().size(), 16u) << j["models_digest"];
  const nlohmann::json jc = nlohmann::json::parse(ReadFileToString(cold.out_dir + "/results.json"));
  EXPECT_TRUE(jc["models_file"].is_null());
  EXPECT_TRUE(jc["models_digest"].is_null());
}

}  // namespace
}  // namespace lagr::tools
