// Sensor faults (vehicle/model/fault_schedule.h, sensor_faults.h): the
// `faults:` schema decodes strictly (file:line:col: key errors), random faults
// draw from streams of their own, and each non-camera fault kind changes the
// readings of its own sensor, in its window, and no other reading (the camera
// kinds: tests/tools/course_simulation_faults_test.cc).
#include "vehicle/model/sensor_faults.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/world/world_loader.h"
#include "tests/vehicle/vehicle_test_helpers.h"
#include "tools/common/config_error.h"
#include "tools/common/yaml_map.h"
#include "vehicle/model/simulated_robot.h"

namespace lagr::vehicle {
namespace {

FaultSchedule Parse(const std::string& text) {
  YamlMap root = FaultFile().Parse(text, "faults.yaml");
  FaultSchedule s = FaultSchedule::FromYaml(root);
  root.Finish();
  return s;
}

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FaultScheduleTest, DecodesEveryKind) {
  const FaultSchedule s = Parse(
      "faults:\n"
      "  - {kind: gps_outage, at_s: 10, duration_s: 30}\n"
      "  - {kind: gps_jump, rate_per_min: 0.5, duration_s: 4, offset_east_m: -3, offset_north_m: 2}\n"
      "  - {kind: gyro_bias, at_s: 5, duration_s: 60, gyro_bias_radps: -0.01, run: 2}\n"
      "  - {kind: encoder_dropout, at_s: 1, duration_s: 2}\n"
      "  - {kind: camera_drop, probability: 0.1}\n"
      "  - {kind: camera_late, at_s: 3, duration_s: 1, delay_s: 0.3}\n"
      "  - {kind: pair_lost, at_s: 0, duration_s: 20, pair: 1}\n"
      "  - {kind: bumper_stuck, at_s: 8, duration_s: 15}\n");
  ASSERT_EQ(s.faults.size(), 8u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kGpsOutage);
  EXPECT_DOUBLE_EQ(*s.faults[0].at_s, 10.0);
  EXPECT_DOUBLE_EQ(s.faults[0].duration_s, 30.0);
  EXPECT_EQ(s.faults[1].kind, FaultKind::kGpsJump);
  EXPECT_FALSE(s.faults[1].at_s);
  EXPECT_DOUBLE_EQ(*s.faults[1].rate_per_min, 0.5);
  EXPECT_DOUBLE_EQ(s.faults[1].offset_east_m, -3.0);
  EXPECT_DOUBLE_EQ(s.faults[1].offset_north_m, 2.0);
  EXPECT_EQ(s.faults[2].run, 2);
  EXPECT_DOUBLE_EQ(s.faults[2].gyro_bias_radps, -0.01);
  EXPECT_DOUBLE_EQ(*s.faults[4].probability, 0.1);
  EXPECT_DOUBLE_EQ(s.faults[5].delay_s, 0.3);
  EXPECT_EQ(s.faults[6].pair, 1);
  EXPECT_EQ(s.faults[7].kind, FaultKind::kBumperStuck);
  EXPECT_TRUE(Parse("faults: []\n").empty());
}

TEST(FaultScheduleTest, BadInputNamesFileLineColumnAndKey) {
  EXPECT_EQ(ErrorOf("faults:\n  - {kind: gps_outage, at_s: 1, duraton_s: 3}\n"),
            "faults.yaml:2:33: faults[0].duraton_s: unknown key")
      << "a misspelt key";
  const std::string kind = ErrorOf("faults:\n  - {kind: gps_dropout, at_s: 1}\n");
  EXPECT_NE(kind.find("faults.yaml:2:6: faults[0].kind: 'gps_dropout' is not one of: gps_outage"), std::string::npos) << kind;
  const std::string range = ErrorOf("faults:\n  - kind: camera_drop\n    probability: 1.5\n");
  EXPECT_NE(range.find("faults.yaml:3:5: faults[0].probability: 1.5 is out of range"), std::string::npos) << range;
  const std::string none = ErrorOf("faults:\n  - {kind: gps_outage, duration_s: 3}\n");
  EXPECT_NE(none.find("faults.yaml:2:5: faults[0]: give exactly one of at_s, rate_per_min, probability"),
            std::string::npos)
      << none;
  const std::string per_tick = ErrorOf("faults:\n  - {kind: gps_outage, probability: 0.5}\n");
  EXPECT_NE(per_tick.find("faults.yaml:2:5: faults[0]: probability is for camera_drop"), std::string::npos)
      << per_tick;
  EXPECT_EQ(ErrorOf("faults:\n  - {at_s: 1, duration_s: 3}\n"), "faults.yaml:2:5: faults[0]: missing required key 'kind'")
      << "no kind is assumed";
  const std::string top = ErrorOf("faults: []\nfault: []\n");
  EXPECT_NE(top.find("faults.yaml:2:1: fault"), std::string::npos) << top;
}

TEST(FaultScheduleTest, AWorldFileCarriesItsFaults) {
  const std::string path = ::testing::TempDir() + "/world_with_faults.yaml";
  {
    std::ofstream f(path);
    f << "name: faulty\n"
         "terrain: {min: [-10, -10], max: [10, 10], resolution_m: 0.5, base_material: dirt}\n"
         "course: {start: [-5, 0], goal: [5, 0]}\n"
         "faults:\n"
         "  - {kind: bumper_stuck, at_s: 2, duration_s: 5}\n";
  }
  EXPECT_NO_THROW(sim::LoadWorld(path)) << "the world loader lets faults: stand";
  const FaultSchedule s = FaultSchedule::LoadFromWorldFile(path);
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kBumperStuck);
}

std::vector<double> WindowStarts(const SensorFaults& f, FaultKind kind) {
  std::vector<double> starts;
  for (const InjectedFault& i : f.Injected(1e9)) {
    if (i.kind == kind) starts.push_back(i.start_s);
  }
  return starts;
}

TEST(SensorFaultsTest, EachKindDrawsFromItsOwnStream) {
  FaultSpec outage;
  outage.kind = FaultKind::kGpsOutage;
  outage.rate_per_min = 2.0;
  outage.duration_s = 3.0;
  FaultSpec dropout = outage;
  dropout.kind = FaultKind::kEncoderDropout;
  SensorFaults alone({{outage}}, 42);
  SensorFaults with_other({{dropout, outage}}, 42);  // another kind, listed first
  SensorFaults other_seed({{outage}}, 43);
  alone.StartRun(1, 600.0);
  with_other.StartRun(1, 600.0);
  other_seed.StartRun(1, 600.0);
  const std::vector<double> starts = WindowStarts(alone, FaultKind::kGpsOutage);
  // 600 s at 2 a minute, each 3 s long: about 600 / (30 + 3) = 18 windows.
  EXPECT_GT(starts.size(), 8u);
  EXPECT_LT(starts.size(), 32u);
  EXPECT_EQ(WindowStarts(with_other, FaultKind::kGpsOutage), starts) << "adding a kind moved another's draws";
  EXPECT_NE(WindowStarts(other_seed, FaultKind::kGpsOutage), starts);
  alone.StartRun(2, 600.0);
  EXPECT_NE(WindowStarts(alone, FaultKind::kGpsOutage), starts) << "each run draws anew";
}

// Every reading of a few seconds of driving straight, with or without faults.
struct Readings {
  std::vector<GpsFix> gps;
  std::vector<ImuSample> imu;
  std::vector<WheelEncoders> encoders;
  std::vector<IrRanges> ir;
  std::vector<BumperState> bumper;
  std::vector<MotorState> motors;
};

Readings Drive(const FaultSchedule& schedule, double seconds = 4.0) {
  sim::World w = testing::FlatWorld();
  w.course.start_m = Eigen::Vector2d(0.0, 0.0);
  testing::RobotWorld rw(w);
  SimulatedRobot robot(rw.world, rw.heightfield, testing::DefaultVehicleConfig(), testing::DefaultSensorConfig(), 7);
  SensorFaults faults(schedule, 7);
  faults.StartRun(1, 100.0);
  if (!schedule.empty()) robot.SetFaults(&faults);
  Readings out;
  while (robot.time_s() < seconds - 1e-9) {
    const RobotStepResult r = robot.Step({robot.time_s(), 0.6, 0.6});
    EXPECT_TRUE(r.ok) << r.error;
    if (r.gps) out.gps.push_back(*r.gps);
    if (r.imu) out.imu.push_back(*r.imu);
    if (r.encoders) out.encoders.push_back(*r.encoders);
    if (r.ir) out.ir.push_back(*r.ir);
    if (r.bumper) out.bumper.push_back(*r.bumper);
    if (r.motors) out.motors.push_back(*r.motors);
  }
  return out;
}

FaultSchedule One(FaultKind kind, double at_s = 1.0, double duration_s = 1.5) {
  FaultSpec f;
  f.kind = kind;
  f.at_s = at_s;
  f.duration_s = duration_s;
  return FaultSchedule{{f}};
}

bool InWindow(double t_s) { return t_s >= 1.0 && t_s < 2.5; }

bool Same(const GpsFix& a, const GpsFix& b) {
  return a.t_s == b.t_s && a.valid == b.valid && a.east_m == b.east_m && a.north_m == b.north_m &&
         a.latitude_deg == b.latitude_deg && a.longitude_deg == b.longitude_deg && a.sigma_m == b.sigma_m;
}
bool Same(const ImuSample& a, const ImuSample& b) {
  return a.t_s == b.t_s && a.accel_mps2 == b.accel_mps2 && a.gyro_radps == b.gyro_radps && a.yaw_rad == b.yaw_rad &&
         a.roll_rad == b.roll_rad && a.pitch_rad == b.pitch_rad;
}
bool Same(const WheelEncoders& a, const WheelEncoders& b) {
  return a.t_s == b.t_s && a.left_ticks == b.left_ticks && a.right_ticks == b.right_ticks;
}
bool Same(const IrRanges& a, const IrRanges& b) {
  return a.t_s == b.t_s && a.left_range_m == b.left_range_m && a.right_range_m == b.right_range_m;
}
bool Same(const BumperState& a, const BumperState& b) { return a.t_s == b.t_s && a.pressed == b.pressed; }
bool Same(const MotorState& a, const MotorState& b) {
  return a.t_s == b.t_s && a.left_current_a == b.left_current_a && a.right_current_a == b.right_current_a &&
         a.slip == b.slip;
}

template <class T>
bool AllSame(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!Same(a[i], b[i])) return false;
  }
  return true;
}

// The streams a fault must leave bit for bit as they were.
void ExpectUntouched(const Readings& clean, const Readings& faulty, const std::string& except) {
  if (except != "gps") {
    EXPECT_TRUE(AllSame(clean.gps, faulty.gps)) << "gps changed";
  }
  if (except != "imu") {
    EXPECT_TRUE(AllSame(clean.imu, faulty.imu)) << "imu changed";
  }
  if (except != "encoders") {
    EXPECT_TRUE(AllSame(clean.encoders, faulty.encoders)) << "encoders changed";
  }
  EXPECT_TRUE(AllSame(clean.ir, faulty.ir)) << "ir changed";
  if (except != "bumper") {
    EXPECT_TRUE(AllSame(clean.bumper, faulty.bumper)) << "bumper changed";
  }
  EXPECT_TRUE(AllSame(clean.motors, faulty.motors)) << "motors changed";
}

TEST(SensorFaultsTest, NoScheduleChangesNothing) {
  const Readings a = Drive({}), b = Drive({});
  ExpectUntouched(a, b, "");
}

TEST(SensorFaultsTest, GpsOutageInvalidatesTheFixesOfItsWindow) {
  const Readings clean = Drive({}), faulty = Drive(One(FaultKind::kGpsOutage));
  ExpectUntouched(clean, faulty, "gps");
  ASSERT_EQ(clean.gps.size(), faulty.gps.size());
  int invalid = 0;
  for (std::size_t i = 0; i < clean.gps.size(); ++i) {
    if (InWindow(clean.gps[i].t_s)) {
      EXPECT_FALSE(faulty.gps[i].valid) << "t " << clean.gps[i].t_s;
      invalid += faulty.gps[i].valid ? 0 : 1;
    } else {
      EXPECT_TRUE(Same(clean.gps[i], faulty.gps[i])) << "t " << clean.gps[i].t_s;
    }
  }
  EXPECT_EQ(invalid, 8) << "1.5 s of 5 Hz fixes (1.2 .. 2.4 s, and 1.0 s itself)";
}

TEST(SensorFaultsTest, GpsJumpOffsetsTheFixesOfItsWindow) {
  FaultSchedule s = One(FaultKind::kGpsJump);
  s.faults[0].offset_east_m = 4.0;
  s.faults[0].offset_north_m = -2.0;
  const Readings clean = Drive({}), faulty = Drive(s);
  ExpectUntouched(clean, faulty, "gps");
  ASSERT_EQ(clean.gps.size(), faulty.gps.size());
  for (std::size_t i = 0; i < clean.gps.size(); ++i) {
    const double de = faulty.gps[i].east_m - clean.gps[i].east_m, dn = faulty.gps[i].north_m - clean.gps[i].north_m;
    const bool in = InWindow(clean.gps[i].t_s);
    EXPECT_NEAR(de, in ? 4.0 : 0.0, 1e-9) << "t " << clean.gps[i].t_s;
    EXPECT_NEAR(dn, in ? -2.0 : 0.0, 1e-9) << "t " << clean.gps[i].t_s;
    EXPECT_EQ(faulty.gps[i].valid, clean.gps[i].valid);
    if (in) {
      EXPECT_NE(faulty.gps[i].longitude_deg, clean.gps[i].longitude_deg);
    }
  }
}

TEST(SensorFaultsTest, GyroBiasStepAddsToTheYawRateInItsWindow) {
  FaultSchedule s = One(FaultKind::kGyroBias);
  s.faults[0].gyro_bias_radps = 0.05;
  const Readings clean = Drive({}), faulty = Drive(s);
  ExpectUntouched(clean, faulty, "imu");
  ASSERT_EQ(clean.imu.size(), faulty.imu.size());
  for (std::size_t i = 0; i < clean.imu.size(); ++i) {
    const Eigen::Vector3d d = faulty.imu[i].gyro_radps - clean.imu[i].gyro_radps;
    EXPECT_NEAR(d.z(), InWindow(clean.imu[i].t_s) ? 0.05 : 0.0, 1e-12) << "t " << clean.imu[i].t_s;
    EXPECT_EQ(d.x(), 0.0);
    EXPECT_EQ(d.y(), 0.0);
    EXPECT_EQ(faulty.imu[i].accel_mps2, clean.imu[i].accel_mps2);
  }
  // The INS's own heading integrates the bias: 0.05 rad/s for 1.5 s.
  EXPECT_NEAR(faulty.imu.back().yaw_rad - clean.imu.back().yaw_rad, 0.075, 0.002);
}

TEST(SensorFaultsTest, EncoderDropoutDeliversNoEncoderReadingsInItsWindow) {
  const Readings clean = Drive({}), faulty = Drive(One(FaultKind::kEncoderDropout));
  ExpectUntouched(clean, faulty, "encoders");
  std::vector<WheelEncoders> expected;
  for (const WheelEncoders& e : clean.encoders) {
    if (!InWindow(e.t_s)) expected.push_back(e);
  }
  EXPECT_EQ(clean.encoders.size() - expected.size(), 90u) << "1.5 s of 60 Hz readings";
  EXPECT_TRUE(AllSame(expected, faulty.encoders));
}

TEST(SensorFaultsTest, StuckBumperReadsPressedInItsWindow) {
  const Readings clean = Drive({}), faulty = Drive(One(FaultKind::kBumperStuck));
  ExpectUntouched(clean, faulty, "bumper");
  ASSERT_EQ(clean.bumper.size(), faulty.bumper.size());
  for (std::size_t i = 0; i < clean.bumper.size(); ++i) {
    EXPECT_FALSE(clean.bumper[i].pressed);
    EXPECT_EQ(faulty.bumper[i].pressed, InWindow(clean.bumper[i].t_s)) << "t " << clean.bumper[i].t_s;
  }
}

}  // namespace
}  // namespace lagr::vehicle
