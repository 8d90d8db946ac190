// Every config declaration of the project (tools/common/settings.h): its
// defaults are valid, and for every number with a bound, a value out of range
// is rejected with the same words when decoded from YAML (plus file:line:col)
// and when a struct built in code is validated.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "perception/learner/perception_options.h"
#include "perception/pose/pose_filter.h"
#include "perception/stereo/stereo_options.h"
#include "planner/planner_options.h"
#include "sim/physics/physics_world.h"
#include "sim/render/render_scene.h"
#include "sim/render/renderer.h"
#include "sim/truth/ground_truth.h"
#include "tests/tools/config_error_helpers.h"
#include "tools/common/settings.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/model/camera_rig_config.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/vehicle_config.h"

namespace lagr {
namespace {

// A value just outside the range (the low side first: whole numbers near the
// high bound of some ranges exceed what a YAML integer may hold).
std::optional<double> OutOfRange(const Range& r, bool integer) {
  if (std::isfinite(r.lo)) return r.lo_open ? r.lo : (integer ? r.lo - 1 : r.lo - 0.5);
  if (std::isfinite(r.hi)) return r.hi_open ? r.hi : (integer ? r.hi + 1 : r.hi + 0.5);
  return std::nullopt;
}

// "a.b" and "key: v" as nested YAML: "a:\n  b:\n    key: v\n".
std::string NestedYaml(const std::string& path, const std::string& key_and_value) {
  std::string yaml, indent;
  size_t begin = 0;
  while (begin < path.size()) {
    const size_t dot = std::min(path.find('.', begin), path.size());
    yaml += indent + path.substr(begin, dot - begin) + ":\n";
    indent += "  ";
    begin = dot + 1;
  }
  return yaml + indent + key_and_value + "\n";
}

template <class T>
void ExpectDecoderAndValidateAgree() {
  const Settings<T>& s = T::Declaration();
  SCOPED_TRACE(s.path());
  EXPECT_EQ(ConfigErrorOf([&] { s.Validate(T{}); }), "no error") << "the defaults must be valid";
  int probed = 0;
  for (const NumericSetting<T>& n : s.NumericSettings()) {
    const std::optional<double> bad = OutOfRange(n.range, n.integer);
    if (!bad) continue;
    T o{};
    n.set(o, *bad);
    const std::string from_code = ConfigErrorOf([&] { s.Validate(o); });
    // A dotted key (a group's) nests like a section.
    const size_t dot = n.key.rfind('.');
    const std::string section = dot == std::string::npos ? s.path() : s.path() + "." + n.key.substr(0, dot);
    const std::string key = dot == std::string::npos ? n.key : n.key.substr(dot + 1);
    const std::string yaml = NestedYaml(section, fmt::format("{}: {}", key, *bad));
    const std::string from_yaml = ConfigErrorOf([&] {
      YamlMap root = YamlMap::LoadString(yaml, "probe.yaml");
      s.FromParent(root);
    });
    const std::string full_key = s.path().empty() ? n.key : s.path() + "." + n.key;
    EXPECT_EQ(from_code.substr(0, full_key.size() + 2), full_key + ": ") << from_code;
    const size_t at = from_yaml.find(": ");
    ASSERT_NE(at, std::string::npos) << from_yaml;
    EXPECT_EQ(from_yaml.substr(0, 10), "probe.yaml") << from_yaml;
    EXPECT_EQ(from_yaml.substr(at + 2), from_code) << "decoded from\n" << yaml;
    ++probed;
  }
  EXPECT_GT(probed, 0) << "no bounded number declared";
}

TEST(ConfigDeclarationsTest, DecoderAndValidateAgreeOnEveryBoundedNumber) {
  ExpectDecoderAndValidateAgree<RobotBody>();
  ExpectDecoderAndValidateAgree<RobotDrive>();
  ExpectDecoderAndValidateAgree<IrRangerMounts>();
  ExpectDecoderAndValidateAgree<RobotCalibration>();
  ExpectDecoderAndValidateAgree<vehicle::BodyConfig>();
  ExpectDecoderAndValidateAgree<vehicle::DriveConfig>();
  ExpectDecoderAndValidateAgree<vehicle::GpsConfig>();
  ExpectDecoderAndValidateAgree<vehicle::ImuConfig>();
  ExpectDecoderAndValidateAgree<vehicle::EncoderConfig>();
  ExpectDecoderAndValidateAgree<vehicle::IrConfig>();
  ExpectDecoderAndValidateAgree<vehicle::BumperConfig>();
  ExpectDecoderAndValidateAgree<vehicle::MotorSensorConfig>();
  ExpectDecoderAndValidateAgree<vehicle::CameraRigConfig>();
  ExpectDecoderAndValidateAgree<perception::PoseFilterOptions>();
  ExpectDecoderAndValidateAgree<perception::PerceptionOptions>();
  ExpectDecoderAndValidateAgree<perception::FeatureWeights>();
  ExpectDecoderAndValidateAgree<perception::StereoOptions>();
  ExpectDecoderAndValidateAgree<planner::WorldModelOptions>();
  ExpectDecoderAndValidateAgree<planner::CostMapOptions>();
  ExpectDecoderAndValidateAgree<planner::OmplPlannerOptions>();
  ExpectDecoderAndValidateAgree<planner::ReplannerOptions>();
  ExpectDecoderAndValidateAgree<planner::PathFollowerOptions>();
  ExpectDecoderAndValidateAgree<planner::ReflexOptions>();
  ExpectDecoderAndValidateAgree<planner::NavigatorOptions>();
  ExpectDecoderAndValidateAgree<sim::RendererOptions>();
  ExpectDecoderAndValidateAgree<sim::VegetationCoreOptions>();
  ExpectDecoderAndValidateAgree<sim::TrueMapOptions>();
  ExpectDecoderAndValidateAgree<sim::PhysicsOptions>();
}

// The entries of a list: decoded from a list entry, validated in a list.
TEST(ConfigDeclarationsTest, DecoderAndValidateAgreeOnCameraPairs) {
  const Settings<vehicle::StereoPairMount>& s = vehicle::StereoPairMount::Declaration();
  int probed = 0;
  for (const NumericSetting<vehicle::StereoPairMount>& n : s.NumericSettings()) {
    const std::optional<double> bad = OutOfRange(n.range, n.integer);
    if (!bad) continue;
    vehicle::CameraRigConfig rig;
    n.set(rig.pairs[1], *bad);
    const std::string from_code = ConfigErrorOf([&] { rig.Validate(); });
    EXPECT_EQ(from_code.substr(0, 16), "cameras.pairs[1]") << from_code;
    const std::string yaml = fmt::format("cameras:\n  pairs:\n    - {{name: a}}\n    - {{{}: {}}}\n", n.key, *bad);
    const std::string from_yaml = ConfigErrorOf([&] {
      YamlMap root = YamlMap::LoadString(yaml, "probe.yaml");
      vehicle::CameraRigConfig::FromYaml(root);
    });
    const size_t at = from_yaml.find(": ");
    ASSERT_NE(at, std::string::npos) << from_yaml;
    EXPECT_EQ(from_yaml.substr(at + 2), from_code) << yaml;
    ++probed;
  }
  EXPECT_EQ(probed, 3);  // yaw, pitch, roll
}

// The top-level declarations and those of sections with no number of their own.
TEST(ConfigDeclarationsTest, DefaultsOfEveryDeclarationAreValid) {
  EXPECT_NO_THROW(RobotDescription{}.Validate());
  EXPECT_NO_THROW(vehicle::VehicleConfig{}.Validate());
  EXPECT_NO_THROW(vehicle::SensorConfig{}.Validate());
  EXPECT_NO_THROW(planner::PlannerOptions{}.Validate());
}

}  // namespace
}  // namespace lagr
