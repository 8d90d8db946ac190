// The camera rig as mounted: which way each pair looks (checked from where
// known obstacles appear in the rendered labels), what ground is in view, the
// YAML section, and seeded, reproducible pixel noise.
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "perception/stereo/stereo_options.h"
#include "sim/render/auto_exposure.h"
#include "sim/world/heightfield.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/world/world_loader.h"
#include "vehicle/model/camera_rig_config.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/common/yaml_map.h"
#include "vehicle/interface/vehicle_file.h"

namespace lagr {
namespace {

// Flat dirt; a rock 6 m ahead and 3 m to the right, a bale
// 6 m ahead and 3 m to the left (each about 27 deg off the heading: inside one
// pair's view only), and a post straight ahead in both views.
class CameraRigGeometryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new sim::World(sim::LoadWorldFromString(R"(
name: rig_test
terrain: {min: [-20, -20], max: [20, 20], resolution_m: 0.2, base_material: dirt}
obstacles:
  - {kind: rock, name: right_box, position: [6, -3], size: [1, 1, 1]}
  - {kind: bale, name: left_box, position: [6, 3], size: [1, 1, 1]}
  - {kind: box, name: ahead, position: [9, 0], size: [0.3, 0.3, 1.5]}
course: {start: [0, 0], goal: [-10, 0], seed: 4}
)", "camera_rig_geometry_test.yaml"));
    hf_ = new sim::Heightfield(sim::Heightfield::Build(*world_));
    renderer_ = new sim::Renderer(*world_, *hf_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete hf_;
    delete world_;
  }
  // Pixels of the left eye of `pair` showing the solid of the given name's material.
  static int PixelsOf(int pair, const std::string& solid, const vehicle::CameraRigConfig& rig = {}) {
    uint16_t material = 0;
    for (const sim::SolidObstacle& s : world_->solids) {
      if (s.name == solid) material = s.material_id;
    }
    const sim::StereoRenderResult r = sim::RenderStereoFrame(*renderer_, sim::StandingPose(*hf_, 0, 0, 0),
                                                             rig.PairModel(pair), pair, 0.0, {}, 1, false);
    int n = 0;
    for (uint16_t id : r.left_truth.labels.material_id) n += id == material;
    return n;
  }
  static sim::World* world_;
  static sim::Heightfield* hf_;
  static sim::Renderer* renderer_;
};
sim::World* CameraRigGeometryTest::world_ = nullptr;
sim::Heightfield* CameraRigGeometryTest::hf_ = nullptr;
sim::Renderer* CameraRigGeometryTest::renderer_ = nullptr;

TEST_F(CameraRigGeometryTest, LeftPairLooksRight) {
  EXPECT_GT(PixelsOf(0, "right_box"), 200);
  EXPECT_EQ(PixelsOf(0, "left_box"), 0);
}

TEST_F(CameraRigGeometryTest, RightPairLooksLeft) {
  EXPECT_GT(PixelsOf(1, "left_box"), 200);
  EXPECT_EQ(PixelsOf(1, "right_box"), 0);
}

TEST_F(CameraRigGeometryTest, ViewsOverlapAhead) {
  EXPECT_GT(PixelsOf(0, "ahead"), 100);
  EXPECT_GT(PixelsOf(1, "ahead"), 100);
}

TEST_F(CameraRigGeometryTest, GroundFromAboutOneMetreToTheHorizon) {
  const vehicle::CameraRigConfig rig;
  for (int pair = 0; pair < 2; ++pair) {
    const StereoPairModel m = rig.PairModel(pair);
    const sim::StereoRenderResult r =
        sim::RenderStereoFrame(*renderer_, sim::StandingPose(*hf_, 0, 0, 0), m, pair, 0.0, {}, 1, false);
    const PinholeIntrinsics& K = m.intrinsics;
    // Bottom-centre pixel: ground; its horizontal distance from the camera.
    const int u = K.width / 2, v = K.height - 1;
    const size_t i = static_cast<size_t>(v) * K.width + u;
    ASSERT_EQ(r.left_truth.labels.true_class[i], sim::TrueClass::kGround);
    const double z = r.left_truth.depth_m.data[i];
    const Eigen::Vector3d p_C((u - K.cx_px) * z / K.fx_px, (v - K.cy_px) * z / K.fy_px, z);
    const double ground_m = (m.X_VC.linear() * p_C).head<2>().norm();
    EXPECT_GT(ground_m, 0.7) << "pair " << pair;
    EXPECT_LT(ground_m, 1.5) << "pair " << pair;
    // The horizon is in view: the top row is sky.
    int sky = 0;
    for (int c = 0; c < K.width; ++c) sky += r.left_truth.labels.true_class[c] == sim::TrueClass::kNone;
    EXPECT_GT(sky, K.width * 0.9) << "pair " << pair;
  }
}

TEST_F(CameraRigGeometryTest, Renders640x480) {
  vehicle::CameraRigConfig rig;
  rig.width_px = 640;
  rig.height_px = 480;
  const int big = PixelsOf(0, "right_box", rig);
  const int small = PixelsOf(0, "right_box");
  EXPECT_NEAR(big, 4.0 * small, 0.1 * 4.0 * small) << "640x480 " << big << " px, 320x240 " << small << " px";
}

TEST_F(CameraRigGeometryTest, NoiseIsSeededAndReproducible) {
  const vehicle::CameraRigConfig rig;
  const sim::CameraNoise noise{rig.noise_sigma, rig.exposure_gain};
  auto frame = [&](uint64_t seed) {
    return sim::RenderStereoFrame(*renderer_, sim::StandingPose(*hf_, 0, 0, 0), rig.PairModel(0), 0, 0.0, noise, seed, false);
  };
  const sim::StereoRenderResult a = frame(7), b = frame(7), c = frame(8);
  EXPECT_EQ(a.frame.left.data, b.frame.left.data);
  EXPECT_EQ(a.frame.right.data, b.frame.right.data);
  EXPECT_NE(a.frame.left.data, c.frame.left.data);
  // The noise has the configured spread around the clean render.
  double sum2 = 0;
  for (size_t i = 0; i < a.frame.left.data.size(); ++i) {
    const double d = static_cast<double>(a.frame.left.data[i]) - a.left_truth.rgb.data[i];
    sum2 += d * d;
  }
  const double sigma = std::sqrt(sum2 / a.frame.left.data.size());
  EXPECT_NEAR(sigma, rig.noise_sigma, 0.15 * rig.noise_sigma);
}

TEST(CameraRigConfigTest, LagrYamlGivesTheCrossedPairs) {
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::LoadFile(std::string(LAGR_SOURCE_DIR) + "/vehicle/lagr.yaml");
  EXPECT_EQ(rig.width_px, 320);
  EXPECT_EQ(rig.height_px, 240);
  EXPECT_DOUBLE_EQ(rig.rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(rig.baseline_m, 0.12);
  const PinholeIntrinsics K = rig.Intrinsics();
  EXPECT_NEAR(2 * std::atan(0.5 * K.width / K.fx_px) * 180 / M_PI, 65.0, 1e-9);
  // Optical axes: pair 0 (left) points right of +x, pair 1 left of it, both down.
  const Eigen::Vector3d axis0 = rig.X_VC(0).linear().col(2), axis1 = rig.X_VC(1).linear().col(2);
  EXPECT_LT(axis0.y(), -0.2);
  EXPECT_GT(axis1.y(), 0.2);
  EXPECT_LT(axis0.z(), -0.2);
  EXPECT_GT(rig.X_VC(0).translation().y(), rig.X_VC(1).translation().y());  // the left pair sits on the left
}

TEST(CameraRigConfigTest, BadValueNamesFileLineAndKey) {
  YamlMap root = YamlMap::LoadString("cameras:\n  rate_hz: 0\n", "rig.yaml");
  try {
    vehicle::CameraRigConfig::FromYaml(root);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cameras.rate_hz"), std::string::npos) << e.what();
  }
  YamlMap typo = YamlMap::LoadString("cameras:\n  hfov: 60\n", "rig.yaml");
  EXPECT_THROW(vehicle::CameraRigConfig::FromYaml(typo), ConfigError);
}

// Fixed exposure unless asked; the auto exposure keys decode and are checked.
TEST(CameraRigConfigTest, ExposureIsFixedUnlessAskedAndItsKeysAreChecked) {
  EXPECT_EQ(vehicle::CameraRigConfig{}.exposure, sim::ExposureMode::kFixed);
  EXPECT_EQ(vehicle::CameraRigConfig::LoadFile(std::string(LAGR_SOURCE_DIR) + "/vehicle/lagr.yaml").exposure,
            sim::ExposureMode::kFixed);
  YamlMap on = YamlMap::LoadString("cameras:\n  exposure: auto\n  auto_exposure: {target_grey: 90, gain_max: 2}\n",
                                   "rig.yaml");
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::FromYaml(on);
  EXPECT_EQ(rig.exposure, sim::ExposureMode::kAuto);
  EXPECT_DOUBLE_EQ(rig.auto_exposure.target_grey, 90.0);
  EXPECT_DOUBLE_EQ(rig.auto_exposure.gain_max, 2.0);
  EXPECT_DOUBLE_EQ(rig.auto_exposure.gain_min, sim::AutoExposureOptions{}.gain_min);
  for (const auto& [bad, where] : {std::pair{"cameras:\n  exposure: bright\n", "rig.yaml:2:3: cameras.exposure: "},
                                   std::pair{"cameras:\n  auto_exposure:\n    gain_max: 0.5\n",
                                             "rig.yaml:3:5: cameras.auto_exposure.gain_max: 0.5 is out of range"},
                                   std::pair{"cameras:\n  auto_exposure:\n    speed: 2\n",
                                             "rig.yaml:3:5: cameras.auto_exposure.speed"}}) {
    YamlMap m = YamlMap::LoadString(bad, "rig.yaml");
    try {
      vehicle::CameraRigConfig::FromYaml(m);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  }
}

// One to four pairs; each listed pair starts from a pair's defaults.
TEST(CameraRigConfigTest, PairsAreAListOfOneToFour) {
  YamlMap one = YamlMap::LoadString("cameras:\n  pairs:\n    - {name: a, yaw_deg: 5}\n", "rig.yaml");
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::FromYaml(one);
  ASSERT_EQ(rig.pairs.size(), 1u);
  EXPECT_EQ(rig.pairs[0].name, "a");
  EXPECT_DOUBLE_EQ(rig.pairs[0].yaw_deg, 5.0);
  EXPECT_DOUBLE_EQ(rig.pairs[0].pitch_deg, vehicle::StereoPairMount{}.pitch_deg);
  YamlMap four_map = YamlMap::LoadString(
      "cameras:\n  pairs:\n    - {name: a}\n    - {name: b}\n    - {name: c}\n    - {name: d}\n", "rig.yaml");
  EXPECT_EQ(vehicle::CameraRigConfig::FromYaml(four_map).pairs.size(), 4u);
  for (const char* bad : {"cameras:\n  pairs: []\n",
                          "cameras:\n  pairs: [{name: a}, {name: b}, {name: c}, {name: d}, {name: e}]\n"}) {
    YamlMap m = YamlMap::LoadString(bad, "rig.yaml");
    try {
      vehicle::CameraRigConfig::FromYaml(m);
      FAIL() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("rig.yaml:2:3: cameras.pairs: expected 1 to 4 entries"), std::string::npos)
          << e.what();
    }
  }
  vehicle::CameraRigConfig none;
  none.pairs.clear();
  EXPECT_THROW(none.Validate(), ConfigError);
}

// Every YAML example in docs/cameras.md loads, and the cameras example is the default rig.
TEST(CameraRigConfigTest, DocsExamplesLoad) {
  const std::string md = ReadFileToString(std::string(LAGR_SOURCE_DIR) + "/docs/cameras.md");
  int examples = 0;
  for (size_t pos = md.find("```yaml\n"); pos != std::string::npos; pos = md.find("```yaml\n", pos)) {
    pos += 8;
    const std::string text = md.substr(pos, md.find("```", pos) - pos);
    YamlMap root = VehicleFile().Parse(text, "docs/cameras.md");
    if (root.Has("cameras")) {
      const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::FromYaml(root);
      const vehicle::CameraRigConfig defaults;
      EXPECT_EQ(rig.width_px, defaults.width_px);
      EXPECT_DOUBLE_EQ(rig.hfov_deg, defaults.hfov_deg);
      for (int i = 0; i < 2; ++i) EXPECT_TRUE(rig.X_VC(i).isApprox(defaults.X_VC(i))) << "pair " << i;
    }
    if (root.Has("perception")) {
      YamlMap perception = root.RequireMap("perception");
      const perception::StereoOptions o = perception::StereoOptions::FromYaml(perception);
      perception.Finish();
      EXPECT_DOUBLE_EQ(o.reliable_range_m, 6.5);
    }
    root.Finish();
    ++examples;
  }
  EXPECT_EQ(examples, 2);
}

}  // namespace
}  // namespace lagr
