// The learner end to end: one run of the whole stack —
// Bullet, OSMesa cameras, SGBM stereo, the learner, OMPL — on
// tests/data/worlds/e2e_barrier_grass.yaml, driving past a long fence (its
// near end within stereo range, its far part beyond) and a tall-grass patch.
// At every camera tick each §3.2 window is compared with the truth of its
// pixels (the runner's evaluation hook): the models the barrier's windows and
// the grass's windows match must exist with the right traversability, and
// beyond-stereo windows on the barrier must be classified OBSTACLE once the
// learner has a barrier model. One course run serves every case.
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/course/course_runner.h"

namespace lagr::tools {
namespace {

using perception::WindowClass;

struct WindowTally {
  int windows = 0;
  int obstacle = 0;
  int ground = 0;
  double obstacle_share() const { return windows > 0 ? double(obstacle) / windows : 0.0; }
};

struct EndToEndObservations {
  std::map<int, int> barrier_model_hits;  // resolved model id -> barrier windows matching it
  std::map<int, int> grass_model_hits;
  WindowTally barrier_beyond;  // beyond-stereo barrier windows, once an obstacle model exists
  WindowTally grass_beyond;    // beyond-stereo ground windows, likewise
  // Each hit model's obstacle probability at the last tick (through merges).
  std::map<int, double> last_obstacle_probability;
  int ticks = 0;
  int final_obstacle_primes = 0, final_traversable_primes = 0;
  double traversable_below = 0.5;
  bool reached_goal = false;
};

// The truth composition of one window: shares of OBSTACLE and GROUND pixels.
void WindowTruth(const sim::LabelImage& truth, const perception::WindowResult& w, int px, double* obstacle,
                 double* ground) {
  int n_obstacle = 0, n_ground = 0;
  for (int v = w.v0; v < w.v0 + px; ++v)
    for (int u = w.u0; u < w.u0 + px; ++u) {
      const sim::TrueClass c = truth.true_class[truth.index(u, v)];
      n_obstacle += c == sim::TrueClass::kObstacle;
      n_ground += c == sim::TrueClass::kGround;
    }
  *obstacle = double(n_obstacle) / (px * px);
  *ground = double(n_ground) / (px * px);
}

int MostHit(const std::map<int, int>& hits) {
  int best = -1, best_hits = 0;
  for (const auto& [id, n] : hits)
    if (n > best_hits) best = id, best_hits = n;
  return best;
}

class LearnerEndToEndTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    obs_ = new EndToEndObservations;
    CourseRunOptions o;
    o.world = std::string(LAGR_SOURCE_DIR) + "/tests/data/worlds/e2e_barrier_grass.yaml";
    o.runs = 1;
    o.out_dir = ::testing::TempDir() + "/learner_end_to_end";
    o.progress = false;
    o.write_report = false;
    o.operator_views_per_run = 0;
    static CameraTickHook hook([](const CameraTickView& tick) {
      const perception::TraversabilityLearner* learner = &tick.stack->learner();
      const perception::ModelLibrary& library = learner->library();
      const double below = obs_->traversable_below = learner->options().traversable_below;
      obs_->final_obstacle_primes = obs_->final_traversable_primes = 0;
      for (const perception::Model& m : library.models()) {
        if (m.shadow) continue;
        ++(m.ObstacleProbability() >= below ? obs_->final_obstacle_primes : obs_->final_traversable_primes);
      }
      const bool have_obstacle_model = obs_->final_obstacle_primes > 0;
      ++obs_->ticks;
      for (std::size_t k = 0; k < tick.left_truth->size(); ++k) {
        const sim::LabelImage& truth = (*tick.left_truth)[k].labels;
        const perception::WindowClassification& classes = learner->last_classifications()[k];
        for (const perception::WindowResult& w : classes.windows) {
          double obstacle = 0, ground = 0;
          WindowTruth(truth, w, classes.window_px, &obstacle, &ground);
          const bool barrier = obstacle >= 0.75, grass = ground >= 0.95;
          if (w.model_id >= 0) {
            const int id = library.Resolve(w.model_id);
            if (barrier) ++obs_->barrier_model_hits[id];
            if (grass) ++obs_->grass_model_hits[id];
          }
          if (!w.beyond_stereo || !have_obstacle_model) continue;
          WindowTally* t = barrier ? &obs_->barrier_beyond : grass ? &obs_->grass_beyond : nullptr;
          if (!t) continue;
          ++t->windows;
          t->obstacle += w.cls == WindowClass::kObstacle;
          t->ground += w.cls == WindowClass::kGround;
        }
      }
      for (const auto* hits : {&obs_->barrier_model_hits, &obs_->grass_model_hits})
        for (const auto& [id, n] : *hits) obs_->last_obstacle_probability[id] = library.ObstacleProbability(id);
    });
    o.observers = {&hook};
    const CourseRunOutput out = RunCourse(o);
    obs_->reached_goal = !out.results.runs.empty() && out.results.runs.front().reached_goal;
  }
  static void TearDownTestSuite() { delete obs_; }
  static EndToEndObservations* obs_;
};
EndToEndObservations* LearnerEndToEndTest::obs_ = nullptr;

std::string Hits(const std::map<int, int>& hits) {
  std::string s;
  for (const auto& [id, n] : hits) s += "model " + std::to_string(id) + ": " + std::to_string(n) + " windows; ";
  return s;
}

TEST_F(LearnerEndToEndTest, TheRunDrivesPastBoth) {
  EXPECT_TRUE(obs_->reached_goal);
  EXPECT_GT(obs_->ticks, 20);
}

TEST_F(LearnerEndToEndTest, GrassWindowsMatchAModel) {
  EXPECT_GE(obs_->final_traversable_primes, 1);
  const int id = MostHit(obs_->grass_model_hits);
  ASSERT_GE(id, 0) << "no grass window matched any model";
  EXPECT_GE(obs_->grass_model_hits.at(id), 100) << Hits(obs_->grass_model_hits);
}

// The barrier cases below were disabled until 2026-12-13: no OBSTACLE model
// formed on the rendered fence because stereo failed on its texture (a
// perfectly periodic 6 cm diamond mesh over uniform openings: measured 3-4x
// the range error of grass at the same distance and 16-34 % of fence pixels
// off by more than 0.5 m), so 28 % of the fence's labelled points came out
// GROUND and no fence cell reached the 95 % rule of §3.1 step 3. With the
// fence texture of sim/render/procedural_texture.cc (openings showing the mottled
// field behind, sagging, weathered strands) fence range is as good as grass
// and 97.6 % of the fence's labelled points are OBSTACLE.
TEST_F(LearnerEndToEndTest, ModelsOfBothExist) {
  EXPECT_GE(obs_->final_obstacle_primes, 1);
  EXPECT_GE(obs_->final_traversable_primes, 1);
  ASSERT_GE(MostHit(obs_->barrier_model_hits), 0) << "no barrier window matched any model";
  ASSERT_GE(MostHit(obs_->grass_model_hits), 0) << "no grass window matched any model";
  EXPECT_NE(MostHit(obs_->barrier_model_hits), MostHit(obs_->grass_model_hits))
      << "barrier: " << Hits(obs_->barrier_model_hits) << "grass: " << Hits(obs_->grass_model_hits);
}

TEST_F(LearnerEndToEndTest, TheBarriersModelIsNotTraversable) {
  const int id = MostHit(obs_->barrier_model_hits);
  ASSERT_GE(id, 0);
  EXPECT_GE(obs_->last_obstacle_probability.at(id), obs_->traversable_below)
      << "barrier model " << id << "; " << Hits(obs_->barrier_model_hits);
}

TEST_F(LearnerEndToEndTest, TheGrasssModelIsTraversable) {
  const int id = MostHit(obs_->grass_model_hits);
  ASSERT_GE(id, 0);
  EXPECT_LT(obs_->last_obstacle_probability.at(id), obs_->traversable_below)
      << "grass model " << id << "; " << Hits(obs_->grass_model_hits);
}

TEST_F(LearnerEndToEndTest, BeyondStereoBarrierWindowsAreObstacle) {
  const WindowTally& b = obs_->barrier_beyond;
  ASSERT_GE(b.windows, 20) << "too few beyond-stereo barrier windows seen";
  EXPECT_GE(b.obstacle_share(), 0.7) << b.obstacle << " of " << b.windows << " OBSTACLE, " << b.ground << " GROUND";
}

TEST_F(LearnerEndToEndTest, BeyondStereoGrassWindowsAreNotObstacle) {
  // The other side of the coin: the barrier's model does not swallow the field.
  const WindowTally& g = obs_->grass_beyond;
  ASSERT_GE(g.windows, 100);
  EXPECT_LE(g.obstacle_share(), 0.1) << g.obstacle << " of " << g.windows << " OBSTACLE, " << g.ground << " GROUND";
}

}  // namespace
}  // namespace lagr::tools
