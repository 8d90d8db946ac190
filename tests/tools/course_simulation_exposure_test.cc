// Auto exposure in the course's camera ticks (tools/course/course_simulation.h)
// on worlds/quick.yaml with real OSMesa rendering, the robot standing at the
// start: started at gain 3, far too bright, each pair's images darken tick by
// tick to the target brightness; each run starts again from gain 3; the same
// simulation gives the same bytes; with `exposure: fixed` the brightness
// never moves.
#include "tools/course/course_simulation.h"

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/render/auto_exposure.h"
#include "sim/world/world_loader.h"
#include "tools/common/data_dir.h"
#include "tools/common/hash.h"

namespace lagr::tools {
namespace {

// Per run, per tick, per pair: the metered grey of the delivered left and
// right images, and a hash of both.
struct Tick {
  std::vector<double> grey;
  std::vector<uint64_t> hash;
};
using Runs = std::vector<std::vector<Tick>>;

Runs Simulate(const vehicle::CameraRigConfig& rig, int runs = 2, double seconds = 2.0) {
  const sim::World world = sim::LoadWorld(sim::ResolveWorldPath("quick"));
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const std::string vehicle_yaml = DataPath("vehicle/lagr.yaml");
  CourseSimulation sim(world, heightfield, vehicle::VehicleConfig::LoadFile(vehicle_yaml),
                       vehicle::SensorConfig::LoadFile(vehicle_yaml), rig, world.course.seed, {});
  Runs out;
  for (int run = 1; run <= runs; ++run) {
    sim.StartRun(run, sim.CourseStartPose());
    const double t0_s = sim.time_s();
    std::vector<Tick>& ticks = out.emplace_back();
    std::vector<RobotInput> stream;
    while (sim.time_s() < t0_s + seconds - 1e-9) {
      stream.clear();
      const SimulationStep s = sim.Step({sim.time_s(), 0.0, 0.0}, false, stream);
      EXPECT_TRUE(s.ok) << s.error;
      for (const RobotInput& m : stream) {
        const auto* tick = std::get_if<CameraTick>(&m);
        if (!tick) continue;
        Tick& t = ticks.emplace_back();
        for (const StereoFrame& f : tick->frames) {
          t.grey.push_back(0.5 * (sim::MeterGrey(f.left) + sim::MeterGrey(f.right)));
          t.hash.push_back(Fnv1a64::Of(f.left.data) ^ (Fnv1a64::Of(f.right.data) << 1));
        }
      }
    }
  }
  return out;
}

vehicle::CameraRigConfig Rig(sim::ExposureMode mode, double gain) {
  vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::LoadFile(DataPath("vehicle/lagr.yaml"));
  rig.exposure = mode;
  rig.exposure_gain = gain;
  return rig;
}

std::string Trace(const std::vector<Tick>& ticks, std::size_t pair) {
  std::string s;
  for (const Tick& t : ticks) s += fmt::format(" {:.1f}", t.grey[pair]);
  return s;
}

TEST(CourseSimulationExposureTest, EachPairDarkensToTheTargetFromATooBrightStartAndEachRunStartsAgain) {
  const vehicle::CameraRigConfig rig = Rig(sim::ExposureMode::kAuto, 3.0);
  const Runs runs = Simulate(rig);
  ASSERT_EQ(runs.size(), 2u);
  for (std::size_t run = 0; run < runs.size(); ++run) {
    const std::vector<Tick>& ticks = runs[run];
    ASSERT_EQ(ticks.size(), 10u) << "5 Hz for 2 s";
    for (std::size_t pair = 0; pair < 2; ++pair) {
      const std::string trace = Trace(ticks, pair);
      fmt::print("run {} pair {}: delivered grey per tick{}\n", run + 1, pair, trace);
      SCOPED_TRACE(fmt::format("run {} pair {}:{}", run + 1, pair, trace));
      EXPECT_GT(ticks.front().grey[pair], 160) << "gain 3 at the start";
      for (std::size_t k = 1; k < ticks.size(); ++k) EXPECT_LT(ticks[k].grey[pair], ticks[k - 1].grey[pair] + 0.5);
      // 2 s is four time constants: the gain is within 2 % (in log) of the
      // wanted one, so the images within about 2 % of the target.
      EXPECT_NEAR(ticks.back().grey[pair], rig.auto_exposure.target_grey, 4.0);
      // The run starts alike: the first tick of run 2 as bright as run 1's
      // (the noise differs per run).
      EXPECT_NEAR(ticks.front().grey[pair], runs[0].front().grey[pair], 0.5);
    }
  }
}

TEST(CourseSimulationExposureTest, TheSameSimulationGivesTheSameBytesAndFixedExposureNeverMoves) {
  const Runs a = Simulate(Rig(sim::ExposureMode::kAuto, 3.0), 1, 1.0);
  const Runs b = Simulate(Rig(sim::ExposureMode::kAuto, 3.0), 1, 1.0);
  ASSERT_EQ(a[0].size(), b[0].size());
  for (std::size_t k = 0; k < a[0].size(); ++k) EXPECT_EQ(a[0][k].hash, b[0][k].hash) << "tick " << k;
  const Runs fixed = Simulate(Rig(sim::ExposureMode::kFixed, 3.0), 1, 1.0);
  ASSERT_EQ(fixed[0].size(), a[0].size());
  for (std::size_t pair = 0; pair < 2; ++pair) {
    SCOPED_TRACE(fmt::format("pair {}: fixed{}; auto{}", pair, Trace(fixed[0], pair), Trace(a[0], pair)));
    EXPECT_NEAR(fixed[0].front().grey[pair], a[0].front().grey[pair], 0.5) << "both start at gain 3";
    EXPECT_NEAR(fixed[0].back().grey[pair], fixed[0].front().grey[pair], 0.5) << "a fixed gain stays";
    EXPECT_LT(a[0].back().grey[pair], fixed[0].back().grey[pair] - 30) << "auto has darkened";
  }
}

}  // namespace
}  // namespace lagr::tools
