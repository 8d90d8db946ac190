// The onboard stack in each preset of vehicle/onboard/learning_components.h:
// the switches in force are observed in what the stack does, not read back
// from its mode. A synthetic camera looks at textured flat ground with ideal
// range (`stereo: ideal`), so the learner builds models within a few frames
// and classifies the ground beyond stereo range; then
//   appearance: the near-range evidence is the learner's (cell estimates,
//               model values) and not the baseline's per-frame votes;
//   far:        kLearnedFar evidence is sent;
//   experience: the learner's cell under the vehicle is marked driven;
//   probing:    the navigator's probe cost is the planner file's, not 0;
//   memory:     what run 1 put in the world model is still there in run 2.
#include "vehicle/onboard/onboard_stack.h"

#include <cmath>
#include <limits>
#include <random>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/onboard/onboard_test_helpers.h"

namespace lagr::onboard {
namespace {

using ::testing::HasSubstr;

OnboardConfig IdealStereoConfig() {
  const std::string src = LAGR_SOURCE_DIR;
  OnboardConfig c = OnboardConfig::Load(src + "/vehicle/lagr.yaml", src + "/planner/planner.yaml");
  c.stereo.mode = perception::StereoMode::kIdeal;
  return c;
}

CourseTask SmallTask(const Eigen::Vector2d& area_min = {-15, -15}, const Eigen::Vector2d& area_max = {15, 15}) {
  CourseTask t;
  t.goal_W_m = {10, 0};
  t.area_min_W_m = area_min;
  t.area_max_W_m = area_max;
  return t;
}

// Pair 0's frame of textured flat ground (z = 0 of W) seen by a camera 1 m up,
// pitched 20 degrees down, looking along +x of the vehicle at X_WV.
StereoFrame FlatGroundFrame(double t_s, const Eigen::Isometry3d& X_WV, uint64_t seed) {
  StereoFrame f;
  f.t_s = t_s;
  f.pair_index = 0;
  const int w = 320, h = 240;
  f.model.intrinsics = {w, h, 250.0, 250.0, w / 2.0, h / 2.0};
  f.model.baseline_m = 0.12;
  const double th = 20.0 * M_PI / 180.0;
  f.model.X_VC.linear().col(0) = Eigen::Vector3d(0, -1, 0);                          // image right
  f.model.X_VC.linear().col(1) = Eigen::Vector3d(-std::sin(th), 0, -std::cos(th));  // image down
  f.model.X_VC.linear().col(2) = Eigen::Vector3d(std::cos(th), 0, -std::sin(th));   // optical axis
  f.model.X_VC.translation() = Eigen::Vector3d(0, 0, 1.0);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> noise(-25, 25);
  f.left = {w, h, std::vector<uint8_t>(static_cast<std::size_t>(w) * h * 3)};
  const int base[3] = {70, 120, 50};
  for (std::size_t i = 0; i < f.left.data.size(); ++i) f.left.data[i] = static_cast<uint8_t>(base[i % 3] + noise(rng));
  f.right = f.left;
  f.ideal_depth_m = {w, h, std::vector<float>(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::quiet_NaN())};
  const Eigen::Isometry3d X_WC = X_WV * f.model.X_VC;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray_W = X_WC.linear() * Eigen::Vector3d((u - w / 2.0) / 250.0, (v - h / 2.0) / 250.0, 1.0);
      if (ray_W.z() >= -1e-6) continue;  // sky
      f.ideal_depth_m.data[static_cast<std::size_t>(v) * w + u] = static_cast<float>(-X_WC.translation().z() / ray_W.z());
    }
  }
  return f;
}

// What a mode did, as switches.
struct Observed {
  LearningComponents components;
  bool learner_ran = false;
  bool baseline_votes = false;  // per-frame stereo votes were sent
  int frames = 0;
};

Observed Drive(const OnboardMode& mode) {
  const CourseTask task = SmallTask();
  OnboardStack stack(IdealStereoConfig(), task, mode);
  Observed o;
  stack.Receive(RunStart{0.0, 1, true});
  for (int k = 0; k < 4; ++k) stack.Receive(CameraTick{0.2 * k, {FlatGroundFrame(0.2 * k, task.X_WV_start, k + 1)}});
  for (const TraversabilityEvidence& e : stack.pending_evidence()) {
    o.baseline_votes = o.baseline_votes || (!e.cell_estimates && !e.cells.empty());
    for (const CellEvidence& c : e.cells) {
      if (c.source == EvidenceSource::kLearnedFar) o.components.far = true;
      else if (e.cell_estimates) o.components.appearance = true;  // the learner's near cells
    }
  }
  o.frames = stack.frames_processed();
  o.learner_ran = stack.learner().library().prime_count() > 0;
  const perception::ScrollingGrid<perception::LearnerCell>& grid = stack.learner().grid();
  o.components.experience = grid.at(grid.IndexOf(Eigen::Vector2d(0.0, 0.0))).experience ==
                            perception::CellExperience::kDriven;
  stack.Receive(ControlTick{0.6});  // the navigator fuses the evidence
  o.components.probing = stack.navigator()->options().cost_map.probe_cost > 0.0;
  const Eigen::Vector2d ahead(2.0, 0.0);  // ground the camera saw
  const auto cell = stack.world_model().geometry().CellOf(ahead);
  EXPECT_TRUE(mode.oracle || stack.world_model().ObstacleProbability(cell->ix, cell->iy).has_value())
      << mode.name << ": run 1 saw nothing at 2 m";
  // Something only run 1 knew, as the oracle's caller gives it the true map.
  const auto known = *stack.world_model().geometry().CellOf({-10.0, 10.0});
  stack.world_model().AddObservation({-10.0, 10.0}, 1.0f, EvidenceSource::kBumper);
  stack.Receive(RunEnd{1.0, 1});
  stack.Receive(RunStart{2.0, 2, true});
  o.components.memory = stack.world_model().ObstacleProbability(known.ix, known.iy).has_value();
  EXPECT_EQ(o.components.memory && !mode.oracle,
            stack.world_model().ObstacleProbability(cell->ix, cell->iy).has_value())
      << mode.name << ": what run 1 saw at 2 m";
  EXPECT_EQ(stack.driven_paths().size(), o.components.memory ? 1u : 0u) << mode.name;
  if (o.learner_ran) {
    const bool grid_kept = stack.learner().grid().at(stack.learner().grid().IndexOf(ahead)).has_data();
    EXPECT_EQ(grid_kept, o.components.memory) << mode.name << ": the learner's grid follows the memory switch";
    EXPECT_GT(stack.learner().library().prime_count(), 0) << mode.name << ": models carry over always";
  }
  return o;
}

class OnboardStackPresetTest : public ::testing::TestWithParam<const char*> {};

TEST_P(OnboardStackPresetTest, TheSwitchesInForceAreThePresets) {
  const OnboardMode mode = ParseOnboardMode(GetParam());
  const Observed o = Drive(mode);
  if (mode.oracle) {
    EXPECT_EQ(o.frames, 0) << "the oracle perceives nothing";
    EXPECT_FALSE(o.learner_ran);
  } else {
    EXPECT_EQ(o.frames, 4);
    EXPECT_EQ(o.learner_ran, mode.components.learner_runs()) << mode.name;
    EXPECT_EQ(o.baseline_votes, !mode.components.appearance) << mode.name << ": near-range evidence from the baseline";
  }
  EXPECT_EQ(o.components.ToString(), mode.components.ToString()) << mode.name << " (observed vs preset)";
}

INSTANTIATE_TEST_SUITE_P(EveryPreset, OnboardStackPresetTest,
                         ::testing::Values("geometry", "memory", "learn", "learn-no-memory", "learn-no-appearance",
                                           "learn-no-far", "learn-no-probing", "learn-no-experience", "oracle"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& ch : name) ch = ch == '-' ? '_' : ch;
                           return name;
                         });

TEST(OnboardStackTest, EveryPresetIsCovered) {
  EXPECT_EQ(OnboardPresets().size(), 9u) << "a new preset needs its row in EveryPreset above";
}

// `lagr course --models`: a memory of a course of one size starts the learner
// on another with the same models, and nothing else.
TEST(OnboardStackTest, ModelsFromAnotherCourseLoadWithoutItsMap) {
  const CourseTask here = SmallTask();
  OnboardStack learned(IdealStereoConfig(), here, LearnMode());
  learned.Receive(RunStart{0.0, 1, true});
  for (int k = 0; k < 4; ++k) learned.Receive(CameraTick{0.2 * k, {FlatGroundFrame(0.2 * k, here.X_WV_start, k + 1)}});
  learned.Receive(ControlTick{0.6});
  learned.Receive(RunEnd{1.0, 1});
  const planner::CourseMemory memory = learned.SaveMemory();
  const int models = learned.learner().library().prime_count();
  ASSERT_GT(models, 0);

  const CourseTask there = SmallTask({-40, -25}, {40, 25});  // another course, another size
  OnboardStack stack(IdealStereoConfig(), there, ParseOnboardMode("learn-no-probing"));
  EXPECT_THROW(stack.LoadMemory(memory), std::invalid_argument) << "the whole memory belongs to the other course";
  stack.LoadModels(memory, "here.lagrmem");
  EXPECT_EQ(stack.learner().library().prime_count(), models);
  EXPECT_TRUE(stack.driven_paths().empty());
  const OnboardStack fresh(IdealStereoConfig(), there, ParseOnboardMode("learn-no-probing"));
  EXPECT_TRUE(stack.world_model().SameContents(fresh.world_model())) << "the world model is a fresh one";

  // A memory without the learner's section (a run without the learner), and a
  // stack that runs no learner, are clear errors.
  OnboardStack geometry(IdealStereoConfig(), here, GeometryMode());
  geometry.Receive(RunStart{0.0, 1, true});
  geometry.Receive(RunEnd{1.0, 1});
  const auto error = [](auto f) { return testing::ConfigErrorOf(f); };
  EXPECT_THAT(error([&] { stack.LoadModels(geometry.SaveMemory(), "geometry.lagrmem"); }),
              HasSubstr("geometry.lagrmem: holds no learner models"));
  EXPECT_THAT(error([&] { geometry.LoadModels(memory, "here.lagrmem"); }),
              HasSubstr("here.lagrmem: mode geometry runs no learner"));
  planner::CourseMemory corrupt = memory;
  corrupt.sections.begin()->second[8] = 99;  // the learner state's version
  EXPECT_THAT(error([&] { stack.LoadModels(corrupt, "corrupt.lagrmem"); }),
              HasSubstr("corrupt.lagrmem: learner state: version 99"));
  EXPECT_EQ(stack.learner().library().prime_count(), models) << "a failed load changes nothing";
}

}  // namespace
}  // namespace lagr::onboard
