// The camera faults at the camera tick (tools/course/course_simulation.h), on
// worlds/quick.yaml with real OSMesa rendering: a dropped tick is missing, a
// late one arrives delay_s later with its capture stamp and its images, a lost
// pair's frame is left out; every other message of the robot's input stream
// stays as it was.
#include "tools/course/course_simulation.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/world/world_loader.h"
#include "tools/common/data_dir.h"
#include "tools/common/hash.h"

namespace lagr::tools {
namespace {

struct Delivered {
  double at_s = 0.0;           // when the simulation delivered it
  std::size_t type = 0;        // RobotInput alternative
  double stamp_s = 0.0;
  std::vector<int> pairs;      // camera ticks: the pairs in it
  std::vector<uint64_t> left;  // camera ticks: each frame's left image hash
};

std::vector<Delivered> Simulate(const vehicle::FaultSchedule& faults, double seconds = 2.0) {
  const sim::World world = sim::LoadWorld(sim::ResolveWorldPath("quick"));
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const std::string vehicle_yaml = DataPath("vehicle/lagr.yaml");
  CourseSimulationOptions options;
  options.faults = faults;
  options.fault_horizon_s = 100.0;
  CourseSimulation sim(world, heightfield, vehicle::VehicleConfig::LoadFile(vehicle_yaml),
                       vehicle::SensorConfig::LoadFile(vehicle_yaml), vehicle::CameraRigConfig::LoadFile(vehicle_yaml),
                       world.course.seed, options);
  sim.StartRun(1, sim.CourseStartPose());
  std::vector<Delivered> out;
  std::vector<RobotInput> stream;
  while (sim.time_s() < seconds - 1e-9) {
    stream.clear();
    const SimulationStep s = sim.Step({sim.time_s(), 0.3, 0.3}, false, stream);
    EXPECT_TRUE(s.ok) << s.error;
    for (const RobotInput& m : stream) {
      Delivered d{s.t_s, m.index(), TimeOf(m), {}, {}};
      if (const auto* tick = std::get_if<CameraTick>(&m)) {
        for (const StereoFrame& f : tick->frames) {
          d.pairs.push_back(f.pair_index);
          d.left.push_back(Fnv1a64::Of(f.left.data));
        }
      }
      out.push_back(d);
    }
  }
  return out;
}

vehicle::FaultSchedule One(vehicle::FaultKind kind, double at_s, double duration_s) {
  vehicle::FaultSpec f;
  f.kind = kind;
  f.at_s = at_s;
  f.duration_s = duration_s;
  return vehicle::FaultSchedule{{f}};
}

bool IsTick(const Delivered& d) { return d.type == RobotInput(CameraTick{}).index(); }

std::vector<Delivered> Without(const std::vector<Delivered>& all, bool ticks) {
  std::vector<Delivered> out;
  for (const Delivered& d : all) {
    if (IsTick(d) == ticks) out.push_back(d);
  }
  return out;
}

void ExpectSameReadings(const std::vector<Delivered>& clean, const std::vector<Delivered>& faulty) {
  const std::vector<Delivered> a = Without(clean, false), b = Without(faulty, false);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].type, b[i].type);
    EXPECT_EQ(a[i].stamp_s, b[i].stamp_s);
    EXPECT_EQ(a[i].at_s, b[i].at_s);
  }
}

TEST(CourseSimulationFaultsTest, ADroppedTickIsMissingAndNothingElseChanges) {
  const std::vector<Delivered> clean = Simulate({});
  const std::vector<Delivered> faulty = Simulate(One(vehicle::FaultKind::kCameraDrop, 0.5, 0.5));
  ExpectSameReadings(clean, faulty);
  const std::vector<Delivered> a = Without(clean, true), b = Without(faulty, true);
  ASSERT_EQ(a.size(), 10u) << "5 Hz for 2 s";
  std::vector<Delivered> expected;
  for (const Delivered& d : a) {
    if (!(d.stamp_s >= 0.5 && d.stamp_s < 1.0)) expected.push_back(d);
  }
  ASSERT_EQ(expected.size(), 8u) << "the ticks of 0.6 and 0.8 s dropped";
  ASSERT_EQ(b.size(), expected.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].stamp_s, expected[i].stamp_s);
    EXPECT_EQ(b[i].left, expected[i].left) << "the other ticks' images are the same";
  }
}

TEST(CourseSimulationFaultsTest, ALateTickArrivesLaterWithItsCaptureStampAndImages) {
  vehicle::FaultSchedule s = One(vehicle::FaultKind::kCameraLate, 0.5, 0.2);
  s.faults[0].delay_s = 0.3;
  const std::vector<Delivered> clean = Simulate({});
  const std::vector<Delivered> faulty = Simulate(s);
  ExpectSameReadings(clean, faulty);
  const std::vector<Delivered> a = Without(clean, true), b = Without(faulty, true);
  ASSERT_EQ(a.size(), b.size()) << "late, not lost";
  int late = 0;
  for (const Delivered& d : b) {
    const Delivered* same = nullptr;
    for (const Delivered& c : a) {
      if (c.stamp_s == d.stamp_s) same = &c;
    }
    ASSERT_NE(same, nullptr) << "stamp " << d.stamp_s;
    EXPECT_EQ(d.left, same->left) << "stamp " << d.stamp_s;
    if (d.stamp_s >= 0.5 && d.stamp_s < 0.7) {
      ++late;
      EXPECT_NEAR(d.at_s - d.stamp_s, 0.3, 0.01) << "stamp " << d.stamp_s;
    } else {
      EXPECT_EQ(d.at_s, d.stamp_s);
    }
  }
  EXPECT_EQ(late, 1) << "the tick of 0.6 s";
}

TEST(CourseSimulationFaultsTest, ALostPairIsLeftOutOfTheTicksOfItsWindow) {
  vehicle::FaultSchedule s = One(vehicle::FaultKind::kPairLost, 0.5, 0.8);
  s.faults[0].pair = 1;
  const std::vector<Delivered> clean = Simulate({});
  const std::vector<Delivered> faulty = Simulate(s);
  ExpectSameReadings(clean, faulty);
  const std::vector<Delivered> a = Without(clean, true), b = Without(faulty, true);
  ASSERT_EQ(a.size(), b.size());
  int short_ticks = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].pairs, (std::vector<int>{0, 1}));
    const bool in = a[i].stamp_s >= 0.5 && a[i].stamp_s < 1.3;
    const std::vector<int> pairs = in ? std::vector<int>{0} : std::vector<int>{0, 1};
    EXPECT_EQ(b[i].pairs, pairs) << "stamp " << a[i].stamp_s;
    EXPECT_EQ(b[i].left.front(), a[i].left.front()) << "pair 0 is untouched";
    short_ticks += in ? 1 : 0;
  }
  EXPECT_EQ(short_ticks, 4) << "0.6, 0.8, 1.0 and 1.2 s";
}

}  // namespace
}  // namespace lagr::tools
