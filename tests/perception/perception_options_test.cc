#include "perception/learner/perception_options.h"

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/config_error.h"
#include "vehicle/interface/vehicle_file.h"

namespace lagr::perception {
namespace {

using ::testing::HasSubstr;

std::string DecodeError(const std::string& yaml) {
  try {
    YamlMap root = YamlMap::LoadString(yaml, "test.yaml");
    YamlMap m = root.RequireMap("perception");
    DecodePerceptionOptions(m);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PerceptionOptionsTest, DefaultsAreValidAndFollowThePaper) {
  const PerceptionOptions o;
  EXPECT_NO_THROW(o.Validate());
  EXPECT_EQ(o.grid_cells, 201);
  EXPECT_DOUBLE_EQ(o.cell_size_m, 0.2);
  EXPECT_EQ(o.min_cell_points, 510);
  EXPECT_DOUBLE_EQ(o.min_label_fraction, 0.95);
  EXPECT_EQ(o.model_freeze_points, 10000);
  EXPECT_EQ(o.window_px, 16);
}

TEST(PerceptionOptionsTest, TheVehicleFileLoads) {
  const PerceptionOptions o = LoadPerceptionOptions(LAGR_SOURCE_DIR "/vehicle/lagr.yaml");
  EXPECT_DOUBLE_EQ(o.max_step_m, 0.15);
  EXPECT_EQ(o.grid_cells, 201);
}

TEST(PerceptionOptionsTest, BadValuesNameFileLineAndKey) {
  EXPECT_THAT(DecodeError("perception:\n  window_px: 0\n"), HasSubstr("test.yaml:2:3: perception.window_px"));
  EXPECT_THAT(DecodeError("perception:\n  merge_treshold: 0.1\n"), HasSubstr("merge_treshold"));
  EXPECT_THAT(DecodeError("perception:\n  weights: {rg: -1}\n"), HasSubstr("perception.weights.rg"));
  EXPECT_THAT(DecodeError("perception:\n  grid_cells: 200\n"), HasSubstr("test.yaml:2:3: perception.grid_cells: 200 is not odd"));
  EXPECT_THAT(DecodeError("perception:\n  weights: {rg: 0, gb: 0, intensity: 0, lbp: 0, contrast: 0}\n"),
              HasSubstr("at least one feature weight"));
  // The footprint and the front wheels' contact are the robot's now.
  EXPECT_EQ(DecodeError("perception:\n  footprint_length_m: 1.2\n"),
            "test.yaml:2:3: perception.footprint_length_m: no longer a setting: the footprint is the robot's body: "
            "body.length_m");
  EXPECT_THAT(DecodeError("perception:\n  front_wheel_contact_x_m: 0.225\n"),
              HasSubstr("test.yaml:2:3: perception.front_wheel_contact_x_m: no longer a setting"));
}

TEST(PerceptionOptionsTest, TextureIsThePapersLbpUnlessChosen) {
  EXPECT_EQ(PerceptionOptions{}.texture, TextureFeature::kLbp);
  YamlMap root = YamlMap::LoadString("perception:\n  texture: lbp_riu2_multiscale\n  weights: {lbp_riu2: 0.5}\n",
                                     "test.yaml");
  YamlMap m = root.RequireMap("perception");
  const PerceptionOptions o = DecodePerceptionOptions(m);
  EXPECT_EQ(o.texture, TextureFeature::kLbpRiu2Multiscale);
  EXPECT_EQ(o.weights.lbp_riu2, 0.5);
  EXPECT_THAT(DecodeError("perception:\n  texture: gabor\n"),
              HasSubstr("test.yaml:2:3: perception.texture: 'gabor' is not one of"));
  // Only the chosen texture's weight counts toward "at least one".
  EXPECT_THAT(DecodeError("perception:\n  weights: {rg: 0, gb: 0, intensity: 0, lbp: 0, contrast: 0, lbp_riu2: 1}\n"),
              HasSubstr("at least one feature weight used by this texture"));
  EXPECT_EQ(DecodeError("perception:\n  texture: lbp_riu2_multiscale\n"
                        "  weights: {rg: 0, gb: 0, intensity: 0, lbp: 0, contrast: 0, lbp_riu2: 1}\n"),
            "no error");
}

TEST(PerceptionOptionsTest, EveryYamlExampleInTheDocsLoads) {
  std::ifstream in(LAGR_SOURCE_DIR "/docs/learner.md");
  ASSERT_TRUE(in) << "docs/learner.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  int examples = 0;
  for (std::size_t pos = text.find("```yaml\n"); pos != std::string::npos; pos = text.find("```yaml\n", pos)) {
    const std::size_t start = pos + 8;
    const std::size_t end = text.find("```", start);
    ASSERT_NE(end, std::string::npos);
    YamlMap root = VehicleFile().Parse(text.substr(start, end - start), "docs/learner.md");
    YamlMap m = root.RequireMap("perception");
    const PerceptionOptions o = DecodePerceptionOptions(m);
    EXPECT_DOUBLE_EQ(o.weights.lbp, 0.0);
    ++examples;
    pos = end + 3;
  }
  EXPECT_EQ(examples, 1);
}

}  // namespace
}  // namespace lagr::perception
