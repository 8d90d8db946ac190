// ParallelStereoRenderer draws the same pixels as RenderStereoFrame on one
// renderer, whatever its thread count (each renderer drawing its eyes before
// reading them back), and reads back truth only when asked.
#include "sim/render/parallel_stereo_renderer.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include <gtest/gtest.h>

#include "sim/world/heightfield.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/render/shadow_caster.h"
#include "sim/world/world_loader.h"
#include "vehicle/interface/robot_description.h"

namespace lagr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Two pairs as the LAGR robot mounts them: 320x240, 12 cm baseline, the left
// pair turned 20 deg right and the right pair 20 deg left, 1.2 m up, looking
// 15 deg down (camera optical frame: x right, y down, z forward).
std::array<StereoPairModel, 2> TwoPairs() {
  std::array<StereoPairModel, 2> pairs;
  for (int p = 0; p < 2; ++p) {
    StereoPairModel& m = pairs[p];
    m.intrinsics = {320, 240, 280.0, 280.0, 159.5, 119.5};
    m.baseline_m = 0.12;
    const double yaw = (p == 0 ? -20.0 : 20.0) * kPi / 180, pitch = 15.0 * kPi / 180;
    const Eigen::Matrix3d R_VO = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();  // optical axes
    m.X_VC.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_VO;
    m.X_VC.translation() = Eigen::Vector3d(0.3, p == 0 ? -0.1 : 0.1, 1.2);
  }
  return pairs;
}

class ParallelStereoRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new World(LoadWorldFromString(R"(
name: parallel_render_test
terrain: {min: [-20, -20], max: [20, 20], resolution_m: 0.2, base_material: dirt}
obstacles:
  - {kind: rock, name: rock, position: [6, -3], size: [1, 1, 1]}
  - {kind: bale, name: bale, position: [6, 3], size: [1, 1, 1]}
vegetation:
  - {name: grass, polygon: [[3, -2], [8, -2], [8, 2], [3, 2]]}
  - {name: bush, passable: false, polygon: [[9, -4], [12, -4], [12, 4], [9, 4]]}
course: {start: [0, 0], goal: [-10, 0], seed: 4}
)", "parallel_stereo_renderer_test.yaml"));
    hf_ = new Heightfield(Heightfield::Build(*world_));
  }
  static void TearDownTestSuite() {
    delete hf_;
    delete world_;
  }

  // Each pair its own gain, as auto exposure gives them.
  static constexpr std::array<CameraNoise, 2> kNoise{{{2.0, 1.1}, {2.0, 0.8}}};
  static Eigen::Isometry3d Pose() { return StandingPose(*hf_, 0.5, 0.2, 0.1); }

  // What one renderer gives, one eye after another.
  static std::array<StereoRenderResult, 2> Serial() {
    Renderer renderer(*world_, *hf_);
    const auto pairs = TwoPairs();
    return {RenderStereoFrame(renderer, Pose(), pairs[0], 0, 1.0, kNoise[0], 11, false),
            RenderStereoFrame(renderer, Pose(), pairs[1], 1, 1.0, kNoise[1], 12, false)};
  }
  static std::vector<StereoRenderResult> Parallel(int threads, bool with_truth) {
    ParallelStereoRenderer renderer(*world_, *hf_, threads);
    const auto pairs = TwoPairs();
    const std::array<uint64_t, 2> seeds = {11, 12};
    return renderer.Render(Pose(), pairs, 1.0, kNoise, seeds, with_truth, false);
  }

  static World* world_;
  static Heightfield* hf_;
};
World* ParallelStereoRendererTest::world_ = nullptr;
Heightfield* ParallelStereoRendererTest::hf_ = nullptr;

// Counts bytes that differ, so a failure says how much.
int DifferingBytes(const ImageRgb8& a, const ImageRgb8& b) {
  if (a.data.size() != b.data.size()) return -1;
  int n = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) n += a.data[i] != b.data[i];
  return n;
}

void ExpectSameFrames(const std::array<StereoRenderResult, 2>& serial, const std::vector<StereoRenderResult>& parallel,
                      int threads) {
  ASSERT_EQ(parallel.size(), 2u);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(parallel[p].frame.pair_index, p);
    EXPECT_DOUBLE_EQ(parallel[p].frame.t_s, 1.0);
    EXPECT_EQ(DifferingBytes(parallel[p].frame.left, serial[p].frame.left), 0) << "pair " << p << ", " << threads << " threads";
    EXPECT_EQ(DifferingBytes(parallel[p].frame.right, serial[p].frame.right), 0) << "pair " << p << ", " << threads << " threads";
    EXPECT_DOUBLE_EQ(parallel[p].metered_grey, serial[p].metered_grey) << "pair " << p << ", " << threads << " threads";
  }
}

TEST_F(ParallelStereoRendererTest, OneThreadGivesTheSerialImages) { ExpectSameFrames(Serial(), Parallel(1, false), 1); }
TEST_F(ParallelStereoRendererTest, TwoThreadsGiveTheSerialImages) { ExpectSameFrames(Serial(), Parallel(2, false), 2); }
TEST_F(ParallelStereoRendererTest, ThreeThreadsGiveTheSerialImages) { ExpectSameFrames(Serial(), Parallel(3, false), 3); }

TEST_F(ParallelStereoRendererTest, TheImagesShowTheScene) {
  // Guards the comparisons above against two blank images agreeing.
  const std::vector<StereoRenderResult> r = Parallel(2, true);
  const std::vector<uint8_t>& left = r[0].frame.left.data;
  ASSERT_EQ(left.size(), 320u * 240u * 3u);
  double mean = 0, var = 0;
  for (uint8_t b : left) mean += b;
  mean /= static_cast<double>(left.size());
  for (uint8_t b : left) var += (b - mean) * (b - mean);
  const double sd = std::sqrt(var / static_cast<double>(left.size()));
  EXPECT_GT(sd, 20.0) << "mean " << mean;
  int obstacle = 0;
  for (TrueClass c : r[0].left_truth.labels.true_class) obstacle += c == TrueClass::kObstacle;
  EXPECT_GT(obstacle, 1000) << "obstacle pixels in the left pair's left eye";
}

TEST_F(ParallelStereoRendererTest, TruthMatchesTheSerialRender) {
  const std::array<StereoRenderResult, 2> serial = Serial();
  const std::vector<StereoRenderResult> parallel = Parallel(2, true);
  for (int p = 0; p < 2; ++p) {
    for (const auto& [a, b] : {std::pair{&parallel[p].left_truth, &serial[p].left_truth},
                               std::pair{&parallel[p].right_truth, &serial[p].right_truth}}) {
      EXPECT_EQ(DifferingBytes(a->rgb, b->rgb), 0) << "pair " << p;
      EXPECT_EQ(a->labels.material_id, b->labels.material_id) << "pair " << p;
      EXPECT_EQ(a->labels.true_class, b->labels.true_class) << "pair " << p;
      ASSERT_EQ(a->depth_m.data.size(), b->depth_m.data.size()) << "pair " << p;
      int differ = 0;
      for (std::size_t i = 0; i < a->depth_m.data.size(); ++i) differ += !(a->depth_m.data[i] == b->depth_m.data[i]);
      EXPECT_EQ(differ, 0) << "depth pixels that differ, pair " << p;
    }
  }
}

TEST_F(ParallelStereoRendererTest, WithoutTruthNothingButTheImagesIsReadBack) {
  const std::vector<StereoRenderResult> r = Parallel(2, false);
  for (const StereoRenderResult& f : r) {
    EXPECT_TRUE(f.left_truth.rgb.data.empty());
    EXPECT_TRUE(f.left_truth.depth_m.data.empty());
    EXPECT_TRUE(f.left_truth.labels.true_class.empty());
    EXPECT_TRUE(f.right_truth.labels.material_id.empty());
    EXPECT_TRUE(f.frame.ideal_depth_m.data.empty());
  }
}

TEST_F(ParallelStereoRendererTest, IdealDepthComesFromTheLeftEye) {
  ParallelStereoRenderer renderer(*world_, *hf_, 2);
  const auto pairs = TwoPairs();
  const std::array<uint64_t, 2> seeds = {11, 12};
  const std::vector<StereoRenderResult> r = renderer.Render(Pose(), pairs, 1.0, kNoise, seeds, false, true);
  Renderer serial(*world_, *hf_);
  const StereoRenderResult s = RenderStereoFrame(serial, Pose(), pairs[0], 0, 1.0, kNoise[0], 11, true);
  ASSERT_EQ(s.frame.ideal_depth_m.data.size(), 320u * 240u);
  ASSERT_EQ(r[0].frame.ideal_depth_m.data.size(), s.frame.ideal_depth_m.data.size());
  int differ = 0;
  for (std::size_t i = 0; i < s.frame.ideal_depth_m.data.size(); ++i)
    differ += !(r[0].frame.ideal_depth_m.data[i] == s.frame.ideal_depth_m.data[i]);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(r[1].frame.ideal_depth_m.data.size(), 320u * 240u) << "every pair carries its left eye's depth";
}

TEST_F(ParallelStereoRendererTest, FourThreadsForFourEyesGiveTheSerialImages) {
  ExpectSameFrames(Serial(), Parallel(4, false), 4);
}

// The vehicle's shadow (shadows on, a low sun behind it): each eye draws it
// from the caster in its own request, so two workers give the serial bytes.
TEST_F(ParallelStereoRendererTest, TheVehiclesShadowIsTheSameOnEveryThreadCount) {
  Lighting light = world_->course.lighting;
  light.shadows = true;
  light.sun_azimuth_rad = kPi;  // west, behind a vehicle facing east
  light.sun_elevation_rad = 15 * kPi / 180;
  const ShadowCaster caster = ChassisShadowCaster(RobotBody{}, Pose());
  const auto pairs = TwoPairs();
  Renderer serial_renderer(*world_, *hf_);
  serial_renderer.SetLighting(light);
  const std::array<StereoRenderResult, 2> serial = {
      RenderStereoFrame(serial_renderer, Pose(), pairs[0], 0, 1.0, kNoise[0], 11, false, caster),
      RenderStereoFrame(serial_renderer, Pose(), pairs[1], 1, 1.0, kNoise[1], 12, false, caster)};
  ParallelStereoRenderer parallel(*world_, *hf_, 2);
  parallel.SetLighting(light);
  const std::array<uint64_t, 2> seeds = {11, 12};
  ExpectSameFrames(serial, parallel.Render(Pose(), pairs, 1.0, kNoise, seeds, false, false, caster), 2);
  const std::vector<StereoRenderResult> no_caster = parallel.Render(Pose(), pairs, 1.0, kNoise, seeds, false, false);
  for (int p = 0; p < 2; ++p) {
    EXPECT_GT(DifferingBytes(no_caster[p].frame.left, serial[p].frame.left), 1000) << "pair " << p << ": no shadow seen";
  }
}

TEST_F(ParallelStereoRendererTest, ZeroThreadsIsAnError) {
  EXPECT_THROW(ParallelStereoRenderer(*world_, *hf_, 0), std::invalid_argument);
}

TEST_F(ParallelStereoRendererTest, MismatchedSeedsAreAnError) {
  ParallelStereoRenderer renderer(*world_, *hf_, 1);
  const auto pairs = TwoPairs();
  const std::array<uint64_t, 1> seeds = {11};
  EXPECT_THROW(renderer.Render(Pose(), pairs, 1.0, kNoise, seeds, false, false), std::invalid_argument);
}

TEST_F(ParallelStereoRendererTest, MismatchedNoisesAreAnError) {
  ParallelStereoRenderer renderer(*world_, *hf_, 1);
  const auto pairs = TwoPairs();
  const std::array<uint64_t, 2> seeds = {11, 12};
  EXPECT_THROW(renderer.Render(Pose(), pairs, 1.0, std::span(kNoise).first(1), seeds, false, false),
               std::invalid_argument);
}

}  // namespace
}  // namespace lagr::sim
