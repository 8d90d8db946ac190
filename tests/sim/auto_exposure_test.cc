// Automatic exposure (sim/render/auto_exposure.h) on real OSMesa renders of a
// minimal world: flat dirt with a dark bush-coloured wall 4 m tall to the
// east. A stereo pair standing before the wall sees only wall (a dark view);
// turned west and tilted 35 deg up it sees almost only sky (a bright one). Frame by
// frame with the default options, the dark view ends brighter than at fixed
// unit gain and the bright one darker, each near the target mean; the gain
// moves 1 - exp(-t / time constant) of the way in log space, stays within its
// limits, is one gain for both eyes, and never touches depth or labels.
#include "sim/render/auto_exposure.h"

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/render/parallel_stereo_renderer.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "tests/sim/render_test_helpers.h"

namespace lagr::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kPeriodS = 0.2;  // the rig's 5 Hz
constexpr CameraNoise kFixed{2.0, 1.0};

// Flat dirt; a wall 4 m tall and 16 m wide across x = 2, dark green-brown like brush.
World DarkWallWorld() {
  World w;
  w.name = "auto_exposure_test";
  testing::FlatDirtTerrain(w);
  const uint16_t bush = testing::AddMaterial(w, "bush", "wall", {0.18, 0.22, 0.12}, TrueClass::kObstacle);
  testing::AddBox(w, "bush_wall", bush, {2.5, 0}, {1, 16, 4});
  w.course.seed = 5;
  return w;
}

// A pair on a vehicle at the origin facing east, 1.05 m up, turned `yaw_deg`
// left and `pitch_deg` down (negative: up), as the rig mounts its pairs.
StereoPairModel Pair(double yaw_deg, double pitch_deg) {
  StereoPairModel m;
  m.intrinsics = testing::Intrinsics(320, 240);
  m.baseline_m = 0.12;
  const Eigen::Matrix3d R_VO = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();  // optical axes
  m.X_VC.linear() = Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_VO;
  m.X_VC.translation() = Eigen::Vector3d(0.3, 0.06, 1.05);
  return m;
}
const StereoPairModel& DarkView() {
  static const StereoPairModel m = Pair(0, 5);
  return m;
}
const StereoPairModel& BrightView() {
  static const StereoPairModel m = Pair(180, -35);
  return m;
}

// What a pair delivers over frames of auto exposure.
struct Frames {
  std::vector<double> gains;           // the gain each frame was exposed with
  std::vector<StereoRenderResult> frames;
};

class AutoExposureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = std::make_unique<testing::RenderedWorld>(DarkWallWorld()); }
  static void TearDownTestSuite() { scene_.reset(); }

  static Eigen::Isometry3d X_WV() { return Eigen::Isometry3d::Identity(); }  // at the origin facing east

  static StereoRenderResult Render(const StereoPairModel& model, const CameraNoise& noise, uint64_t seed) {
    return RenderStereoFrame(*scene_->renderer, X_WV(), model, 0, 0.0, noise, seed, true);
  }
  // `n` frames of a still view, auto exposure from `start_gain`, a noise seed per frame.
  static Frames AutoFrames(const StereoPairModel& model, int n, const AutoExposureOptions& options = {},
                           double start_gain = 1.0) {
    AutoExposure exposure(options, kPeriodS, start_gain);
    Frames out;
    for (int k = 0; k < n; ++k) {
      CameraNoise noise = kFixed;
      noise.exposure_gain = exposure.gain();
      out.gains.push_back(exposure.gain());
      out.frames.push_back(Render(model, noise, 100 + static_cast<uint64_t>(k)));
      exposure.Update(out.frames.back().metered_grey);
    }
    out.gains.push_back(exposure.gain());  // the next frame's
    return out;
  }
  // The metered grey of what the camera delivered (gain and noise applied).
  static double DeliveredGrey(const StereoRenderResult& r) {
    return 0.5 * (MeterGrey(r.frame.left) + MeterGrey(r.frame.right));
  }

  static std::unique_ptr<testing::RenderedWorld> scene_;
};
std::unique_ptr<testing::RenderedWorld> AutoExposureTest::scene_;

TEST_F(AutoExposureTest, ADarkWallEndsBrighterAndTheSkyDarkerNearTheTarget) {
  const AutoExposureOptions options;
  for (const bool dark : {true, false}) {
    const StereoPairModel& view = dark ? DarkView() : BrightView();
    const double fixed = DeliveredGrey(Render(view, kFixed, 100));
    const Frames f = AutoFrames(view, 16);  // 3.2 s, 6.4 time constants
    const double scene = f.frames.back().metered_grey, delivered = DeliveredGrey(f.frames.back());
    const double gain = f.gains[15];
    std::string trace;
    for (std::size_t k = 0; k < f.frames.size(); ++k) trace += fmt::format(" {:.1f}", DeliveredGrey(f.frames[k]));
    const std::string seen =
        fmt::format("{} view: scene grey {:.1f} at unit gain, fixed gain delivers {:.1f}; auto gain {:.3f} "
                    "delivers {:.1f} (target {:.0f}); per frame:{}",
                    dark ? "dark wall" : "sky", scene, fixed, gain, delivered, options.target_grey, trace);
    fmt::print("{}\n", seen);
    SCOPED_TRACE(seen);
    if (dark) {
      EXPECT_LT(scene, 60) << "the wall view is dark";
      EXPECT_GT(gain, 1.5);
      EXPECT_GT(delivered, fixed + 30);
    } else {
      EXPECT_GT(scene, 140) << "the sky view is bright";
      EXPECT_LT(gain, 0.8);
      EXPECT_LT(delivered, fixed - 30);
    }
    // The gain's wanted value is within the limits here, so the metered mean
    // of what the camera delivers reaches the target, but for the rounding
    // and clipping of the exposed bytes (noise has zero mean).
    EXPECT_NEAR(delivered, options.target_grey, 3.0);
    EXPECT_NEAR(gain * scene, options.target_grey, 0.3);
  }
}

TEST_F(AutoExposureTest, TheGainMovesOneMinusExpOfTimeOverTimeConstantOfTheWayInLogSpace) {
  const AutoExposureOptions options;  // 0.5 s
  const Frames f = AutoFrames(DarkView(), 8);
  const double wanted = options.target_grey / f.frames[0].metered_grey;
  ASSERT_LT(wanted, options.gain_max) << "within the limits";
  for (std::size_t k = 1; k < f.gains.size(); ++k) {
    const double t_s = static_cast<double>(k) * kPeriodS;
    const double moved = std::log(f.gains[k]) / std::log(wanted);  // from log 1 = 0
    EXPECT_NEAR(moved, 1 - std::exp(-t_s / options.time_constant_s), 1e-9)
        << "after " << k << " frames (" << t_s << " s): gain " << f.gains[k] << ", wanted " << wanted;
  }
  // One time constant, 2.5 frame periods, lies between frames 2 and 3: 63 %
  // of the way (in log gain) is passed there.
  const double at2 = std::log(f.gains[2]) / std::log(wanted), at3 = std::log(f.gains[3]) / std::log(wanted);
  fmt::print("dark view: wanted gain {:.3f}; moved {:.3f} after 0.4 s, {:.3f} after 0.6 s (1 - 1/e = {:.3f})\n",
             wanted, at2, at3, 1 - std::exp(-1.0));
  EXPECT_LT(at2, 1 - std::exp(-1.0));
  EXPECT_GT(at3, 1 - std::exp(-1.0));
  // A still scene meters the same at unit gain every frame, noise or not.
  for (const StereoRenderResult& r : f.frames) EXPECT_DOUBLE_EQ(r.metered_grey, f.frames[0].metered_grey);
}

TEST_F(AutoExposureTest, TheGainStaysWithinItsLimits) {
  AutoExposureOptions tight;
  tight.gain_min = 0.8;
  tight.gain_max = 1.6;
  for (const bool dark : {true, false}) {
    const Frames f = AutoFrames(dark ? DarkView() : BrightView(), 12, tight);
    for (double g : f.gains) {
      EXPECT_GE(g, tight.gain_min);
      EXPECT_LE(g, tight.gain_max);
    }
    EXPECT_NEAR(f.gains.back(), dark ? tight.gain_max : tight.gain_min, 0.02)
        << (dark ? "dark" : "sky") << " view settles at its limit; scene grey " << f.frames[0].metered_grey;
  }
  // Metered extremes, black included, and a start gain beyond the limits.
  const AutoExposureOptions defaults;
  for (const double scene : {0.0, 0.5, 1e-3, 255.0}) {
    AutoExposure e(defaults, kPeriodS, 100.0);
    EXPECT_DOUBLE_EQ(e.gain(), defaults.gain_max) << "start gain clamped";
    for (int k = 0; k < 200; ++k) {
      e.Update(scene);
      ASSERT_GE(e.gain(), defaults.gain_min) << "scene " << scene << ", frame " << k;
      ASSERT_LE(e.gain(), defaults.gain_max) << "scene " << scene << ", frame " << k;
    }
    EXPECT_NEAR(e.gain(), scene == 255.0 ? defaults.target_grey / 255.0 : defaults.gain_max, 1e-9) << "scene " << scene;
  }
}

TEST_F(AutoExposureTest, DepthAndLabelsAreTheSameBytesWithAndWithout) {
  const Frames f = AutoFrames(DarkView(), 6);
  const StereoRenderResult fixed = Render(DarkView(), kFixed, 105);
  const StereoRenderResult& autoexp = f.frames.back();  // noise seed 105 too, gain 2.4 or so
  ASSERT_GT(f.gains[5], 1.5);
  EXPECT_NE(autoexp.frame.left.data, fixed.frame.left.data) << "the images do change";
  for (const auto& [a, b] : {std::pair{&autoexp.left_truth, &fixed.left_truth},
                             std::pair{&autoexp.right_truth, &fixed.right_truth}}) {
    EXPECT_EQ(a->labels.material_id, b->labels.material_id);
    EXPECT_EQ(a->labels.true_class, b->labels.true_class);
    EXPECT_EQ(a->rgb.data, b->rgb.data) << "the clean render";
    ASSERT_EQ(a->depth_m.data.size(), b->depth_m.data.size());
    EXPECT_EQ(0, std::memcmp(a->depth_m.data.data(), b->depth_m.data.data(), a->depth_m.data.size() * sizeof(float)));
  }
}

TEST_F(AutoExposureTest, TheSameFramesGiveTheSameBytes) {
  const Frames a = AutoFrames(BrightView(), 5), b = AutoFrames(BrightView(), 5);
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    EXPECT_EQ(a.gains[k], b.gains[k]) << "frame " << k;
    EXPECT_EQ(a.frames[k].frame.left.data, b.frames[k].frame.left.data) << "frame " << k;
    EXPECT_EQ(a.frames[k].frame.right.data, b.frames[k].frame.right.data) << "frame " << k;
  }
}

// The least-squares gain from clean to delivered bytes, over pixels the gain
// leaves unclipped.
double ImageGain(const ImageRgb8& clean, const ImageRgb8& delivered) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < clean.data.size(); ++i) {
    if (delivered.data[i] >= 250 || delivered.data[i] <= 5) continue;
    num += static_cast<double>(clean.data[i]) * delivered.data[i];
    den += static_cast<double>(clean.data[i]) * clean.data[i];
  }
  return num / den;
}

TEST_F(AutoExposureTest, BothEyesOfAPairShareOneGainAsTheCourseRendersThem) {
  // Three workers for a tick's four eyes: the dark pair's two eyes are
  // exposed on different workers, so only the per-pair gain can match them.
  ParallelStereoRenderer renderer(scene_->world, scene_->heightfield, 3);
  const std::array<StereoPairModel, 2> pairs = {DarkView(), BrightView()};
  std::vector<AutoExposure> exposure(2, AutoExposure(AutoExposureOptions{}, kPeriodS, 1.0));
  std::vector<StereoRenderResult> last;
  for (int k = 0; k < 4; ++k) {
    std::array<CameraNoise, 2> noise = {kFixed, kFixed};
    for (int p = 0; p < 2; ++p) noise[p].exposure_gain = exposure[p].gain();
    const std::array<uint64_t, 2> seeds = {static_cast<uint64_t>(2 * k), static_cast<uint64_t>(2 * k + 1)};
    last = renderer.Render(X_WV(), pairs, k * kPeriodS, noise, seeds, true, false);
    if (k < 3) {
      for (int p = 0; p < 2; ++p) exposure[p].Update(last[p].metered_grey);
    }
  }
  for (int p = 0; p < 2; ++p) {
    const double left = ImageGain(last[p].left_truth.rgb, last[p].frame.left);
    const double right = ImageGain(last[p].right_truth.rgb, last[p].frame.right);
    fmt::print("pair {}: gain {:.4f}; recovered from the images: left {:.4f}, right {:.4f}\n", p, exposure[p].gain(),
               left, right);
    EXPECT_NEAR(left, exposure[p].gain(), 0.01 * exposure[p].gain()) << "pair " << p;
    EXPECT_NEAR(right, exposure[p].gain(), 0.01 * exposure[p].gain()) << "pair " << p;
    EXPECT_NEAR(left / right, 1.0, 0.005) << "pair " << p;
    // Exactly the bytes of each eye's clean render exposed at the pair's gain.
    CameraNoise noise = kFixed;
    noise.exposure_gain = exposure[p].gain();
    const std::array<EyeRequest, 2> eyes =
        StereoEyeRequests(X_WV(), pairs[p], static_cast<uint64_t>(6 + p), true, false);
    ImageRgb8 left_expected = last[p].left_truth.rgb, right_expected = last[p].right_truth.rgb;
    ApplyCameraNoise(left_expected, noise, eyes[0].noise_seed);
    ApplyCameraNoise(right_expected, noise, eyes[1].noise_seed);
    EXPECT_EQ(left_expected.data, last[p].frame.left.data) << "pair " << p;
    EXPECT_EQ(right_expected.data, last[p].frame.right.data) << "pair " << p;
  }
  EXPECT_GT(exposure[0].gain(), 1.5) << "the dark pair brightens";
  EXPECT_LT(exposure[1].gain(), 0.8) << "the sky pair darkens";
}

TEST(MeterGreyTest, IsTheMeanLumaOfEveryFourthPixelOfEveryFourthRow) {
  ImageRgb8 image{8, 8, std::vector<uint8_t>(8 * 8 * 3, 0)};
  // Metered pixels: (0,0), (4,0), (0,4), (4,4). Make one white, one pure green.
  auto set = [&](int u, int v, uint8_t r, uint8_t g, uint8_t b) {
    uint8_t* p = image.data.data() + (static_cast<std::size_t>(v) * 8 + u) * 3;
    p[0] = r, p[1] = g, p[2] = b;
  };
  set(0, 0, 255, 255, 255);
  set(4, 4, 0, 200, 0);
  set(1, 1, 255, 255, 255);  // not metered
  EXPECT_NEAR(MeterGrey(image), (255.0 + 0.587 * 200) / 4, 0.3);
  EXPECT_DOUBLE_EQ(MeterGrey(ImageRgb8{}), 0.0);
}

}  // namespace
}  // namespace lagr::sim
