// Light variants in the course simulation (tools/course/course_simulation.h)
// on worlds/quick.yaml with real OSMesa rendering: each camera tick is also
// rendered under each variant's light; `world` gives the drive's own images
// bit for bit, shadows and overcast give other images of the same frames
// (the simulation checks that their true labels are the drive's).
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/world/world_loader.h"
#include "tools/common/data_dir.h"
#include "tools/common/hash.h"
#include "tools/course/course_simulation.h"
#include "tools/course/light_variant.h"

namespace lagr::tools {
namespace {

TEST(LightVariantRenderTest, WorldRendersTheDrivesImagesAndShadowsAndOvercastOthers) {
  const sim::World world = sim::LoadWorld(sim::ResolveWorldPath("quick"));
  ASSERT_FALSE(world.course.lighting.shadows) << "quick's own light has no shadows";
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const std::string vehicle_yaml = DataPath("vehicle/lagr.yaml");
  CourseSimulationOptions options;
  options.light_variants = ParseLightVariants("world,shadows,overcast");
  CourseSimulation sim(world, heightfield, vehicle::VehicleConfig::LoadFile(vehicle_yaml),
                       vehicle::SensorConfig::LoadFile(vehicle_yaml), vehicle::CameraRigConfig::LoadFile(vehicle_yaml),
                       world.course.seed, options);
  sim.StartRun(1, sim.CourseStartPose());
  std::vector<RobotInput> stream;
  int ticks = 0;
  while (ticks < 3) {
    stream.clear();
    // Creeping forward so the ticks differ.
    const SimulationStep s = sim.Step({sim.time_s(), 0.5, 0.5}, true, stream);
    ASSERT_TRUE(s.ok) << s.error;
    if (!s.camera_tick) continue;
    ++ticks;
    const CameraTick* drive = nullptr;
    for (const RobotInput& m : stream) {
      if (const auto* tick = std::get_if<CameraTick>(&m)) drive = tick;
    }
    ASSERT_NE(drive, nullptr);
    ASSERT_EQ(s.light_ticks.size(), 3u);
    ASSERT_EQ(s.left_truth.size(), drive->frames.size());
    for (std::size_t l = 0; l < 3; ++l) {
      const CameraTick& t = s.light_ticks[l];
      EXPECT_EQ(t.t_s, drive->t_s);
      ASSERT_EQ(t.frames.size(), drive->frames.size());
      for (std::size_t p = 0; p < t.frames.size(); ++p) {
        const StereoFrame& a = drive->frames[p];
        const StereoFrame& b = t.frames[p];
        EXPECT_EQ(b.pair_index, a.pair_index);
        EXPECT_EQ(b.t_s, a.t_s);
        const uint64_t ha = Fnv1a64::Of(a.left.data), hb = Fnv1a64::Of(b.left.data);
        const uint64_t ra = Fnv1a64::Of(a.right.data), rb = Fnv1a64::Of(b.right.data);
        if (l == 0) {
          EXPECT_EQ(hb, ha) << "world: tick " << ticks << " pair " << p << " left image";
          EXPECT_EQ(rb, ra) << "world: tick " << ticks << " pair " << p << " right image";
        } else {
          EXPECT_NE(hb, ha) << options.light_variants[l].name << ": tick " << ticks << " pair " << p;
          EXPECT_NE(rb, ra) << options.light_variants[l].name << ": tick " << ticks << " pair " << p;
        }
      }
    }
  }
}

}  // namespace
}  // namespace lagr::tools
