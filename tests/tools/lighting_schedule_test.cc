// The lighting schedule (sim::Course::LightingOfRun, `lagr course --lighting`)
// on worlds/quick.yaml with real OSMesa rendering: run 2 under another sun
// sees other images of the same place, with the same true labels; `--lighting`
// entries are solar times or sun angles, and a bad one is an error naming it.
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/world/world_loader.h"
#include "tests/tools/config_error_helpers.h"
#include "tools/common/data_dir.h"
#include "tools/common/hash.h"
#include "tools/course/course_simulation.h"
#include "tools/course/lighting_option.h"

namespace lagr::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct FirstTick {
  std::vector<uint64_t> left_rgb;     // per pair, the left image's hash
  std::vector<uint64_t> left_labels;  // per pair, the left eye's true classes' hash
};

// The first camera tick of runs 1 and 2 from the course start, standing still.
std::vector<FirstTick> FirstTicksOfTwoRuns(const sim::World& world) {
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const std::string vehicle_yaml = DataPath("vehicle/lagr.yaml");
  CourseSimulation sim(world, heightfield, vehicle::VehicleConfig::LoadFile(vehicle_yaml),
                       vehicle::SensorConfig::LoadFile(vehicle_yaml), vehicle::CameraRigConfig::LoadFile(vehicle_yaml),
                       world.course.seed, {});
  std::vector<FirstTick> out;
  for (int run = 1; run <= 2; ++run) {
    sim.StartRun(run, sim.CourseStartPose());
    std::vector<RobotInput> stream;
    for (;;) {
      stream.clear();
      const SimulationStep s = sim.Step({sim.time_s(), 0.0, 0.0}, true, stream);
      EXPECT_TRUE(s.ok) << s.error;
      if (!s.camera_tick) continue;
      FirstTick t;
      for (const RobotInput& m : stream) {
        if (const auto* tick = std::get_if<CameraTick>(&m)) {
          for (const StereoFrame& f : tick->frames) t.left_rgb.push_back(Fnv1a64::Of(f.left.data));
        }
      }
      for (const sim::RenderedView& v : s.left_truth) {
        std::vector<uint8_t> classes(v.labels.true_class.size());
        for (std::size_t i = 0; i < classes.size(); ++i) classes[i] = static_cast<uint8_t>(v.labels.true_class[i]);
        t.left_labels.push_back(Fnv1a64::Of(classes));
      }
      out.push_back(t);
      break;
    }
  }
  return out;
}

TEST(LightingScheduleTest, AnotherSunInRunTwoChangesItsImagesAndNotItsTruth) {
  sim::World steady = sim::LoadWorld(sim::ResolveWorldPath("quick"));
  steady.course.lighting.shadows = true;
  sim::World changing = steady;
  steady.course.run_lighting = ParseLightingOption("09:00", steady.course);
  changing.course.run_lighting = ParseLightingOption("09:00,15:00", changing.course);
  const std::vector<FirstTick> a = FirstTicksOfTwoRuns(steady), b = FirstTicksOfTwoRuns(changing);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  ASSERT_FALSE(a[1].left_rgb.empty());
  EXPECT_EQ(a[0].left_rgb, b[0].left_rgb) << "run 1 at 09:00 in both";
  EXPECT_NE(a[1].left_rgb, b[1].left_rgb) << "run 2 at 09:00 against 15:00";
  EXPECT_EQ(a[1].left_labels, b[1].left_labels) << "the truth of run 2 is the same under either sun";
  EXPECT_EQ(a[0].left_labels, a[1].left_labels);
}

TEST(LightingOptionTest, SolarTimesAndAnglesGiveTheSunOfEachRun) {
  sim::Course course;  // latitude 39.1 deg
  const std::vector<sim::Lighting> l = ParseLightingOption("09:00,12:00,250/30", course);
  ASSERT_EQ(l.size(), 3u);
  // Solar noon on 21 June at 39.1 deg north: due south, 90 - 39.14 + 23.44 deg high.
  EXPECT_NEAR(l[1].sun_elevation_rad / kDeg, 90 - 39.1357 + 23.44, 0.3);
  EXPECT_NEAR(l[1].sun_azimuth_rad / kDeg, -90, 0.5);
  // At 9:00 the sun is in the east (azimuth from east between -60 and 30 deg) and lower.
  EXPECT_GT(l[0].sun_azimuth_rad / kDeg, -60);
  EXPECT_LT(l[0].sun_azimuth_rad / kDeg, 30);
  EXPECT_LT(l[0].sun_elevation_rad, l[1].sun_elevation_rad);
  EXPECT_NEAR(l[2].sun_azimuth_rad / kDeg, 250, 1e-9);
  EXPECT_NEAR(l[2].sun_elevation_rad / kDeg, 30, 1e-9);
  EXPECT_EQ(course.LightingOfRun(5), course.lighting);
}

TEST(LightingOptionTest, ABadEntryIsAnErrorNamingIt) {
  const sim::Course course;
  EXPECT_NE(ConfigErrorOf([&] { ParseLightingOption("09:00,noon", course); }).find("--lighting: 'noon'"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([&] { ParseLightingOption("23:30", course); }).find("2 deg above the horizon"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([&] { ParseLightingOption("100/95", course); }).find("elevation"), std::string::npos);
}

TEST(LightingOptionTest, TheWorldsScheduleGivesEachRunItsEntryAndTheLastForLaterRuns) {
  const sim::World w = sim::LoadWorldFromString(R"(
name: lit
terrain: {min: [-20, -20], max: [20, 20], base_material: field_grass}
course:
  start: [-12, 0]
  goal: [12, 0]
  shadows: true
  lighting:
    - {sun_azimuth_deg: 90, sun_elevation_deg: 30}
    - {solar_time: "15:00", overcast: 0.5}
)", "lit.yaml");
  EXPECT_NEAR(w.course.LightingOfRun(1).sun_azimuth_rad / kDeg, 90, 1e-9);
  EXPECT_TRUE(w.course.LightingOfRun(1).shadows) << "the course's own keys hold in each entry";
  EXPECT_EQ(w.course.LightingOfRun(1).overcast, 0.0);
  EXPECT_EQ(w.course.LightingOfRun(2).overcast, 0.5);
  EXPECT_EQ(w.course.LightingOfRun(3), w.course.LightingOfRun(2));
}

TEST(LightingOptionTest, BadLightKeysInAWorldNameTheKey) {
  const auto error_of = [](const std::string& course_keys) {
    return ConfigErrorOf([&] {
      sim::LoadWorldFromString("name: lit\nterrain: {min: [-20, -20], max: [20, 20], base_material: field_grass}\n"
                               "course:\n  start: [-12, 0]\n  goal: [12, 0]\n" + course_keys, "lit.yaml");
    });
  };
  EXPECT_NE(error_of("  solar_time: \"9h\"\n").find("course.solar_time"), std::string::npos);
  EXPECT_NE(error_of("  solar_time: \"09:00\"\n  sun_elevation_deg: 30\n").find("not both"), std::string::npos);
  EXPECT_NE(error_of("  overcast: 1.5\n").find("course.overcast"), std::string::npos);
  EXPECT_NE(error_of("  lighting:\n    - {sun_elevation: 30}\n").find("sun_elevation"), std::string::npos);
}

}  // namespace
}  // namespace lagr::tools
