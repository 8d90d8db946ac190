#include "tools/robot_log.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "vehicle/interface/config_error.h"

namespace lagr::tools {
namespace {

using ::testing::HasSubstr;

class RobotLogTest : public ::testing::Test {
 protected:
  std::string PathFor(const std::string& name) {
    const std::string dir = ::testing::TempDir() + "/robot_log_test";
    std::filesystem::create_directories(dir);
    const std::string p = dir + "/" + name;
    std::filesystem::remove(p);
    return p;
  }

  static StereoFrame MakeFrame(int pair) {
    StereoFrame f;
    f.t_s = 1.2 + pair;
    f.pair_index = pair;
    f.model.intrinsics = {8, 4, 5.0, 5.0, 4.0, 2.0};
    f.model.baseline_m = 0.12;
    f.model.X_VC.translation() = Eigen::Vector3d(0.1, 0.2, 1.0);
    for (ImageRgb8* img : {&f.left, &f.right}) {
      img->width = 8;
      img->height = 4;
      img->data.resize(8 * 4 * 3);
      for (std::size_t i = 0; i < img->data.size(); ++i) img->data[i] = static_cast<uint8_t>(i * 7 + pair);
    }
    return f;
  }
};

TEST_F(RobotLogTest, RoundTripsEveryMessageTypeBitExactly) {
  const std::string path = PathFor("all.db");
  GpsFix gps{0.2, true, 39.1, -77.2, 1.0 / 3.0, -2.5, 0.7};
  ImuSample imu;
  imu.t_s = 0.01;
  imu.accel_mps2 = {0.1, 0.2, 9.81};
  imu.gyro_radps = {1e-3, -2e-3, 0.3};
  imu.yaw_rad = 0.123456789;
  WheelEncoders enc{0.05, 1234, -56, 512, 0.2};
  IrRanges ir{0.1, 0.8, 1.0, 1.0};
  BumperState bump{0.3, true};
  MotorState motor{0.3, 4.5, 3.25, 0.1};
  WheelCommand cmd{0.4, 1.0, -1.0};
  PoseEstimate pose;
  pose.t_s = 0.4;
  pose.X_WV.translation() = Eigen::Vector3d(3.0, 4.0, 0.0);
  pose.yaw_rad = 0.5;
  {
    RobotLogWriter w(path);
    w.SetMetadata("world", "flat");
    for (const LogPayload& p : std::vector<LogPayload>{imu, enc, ir, gps, bump, motor, MakeFrame(0), MakeFrame(1),
                                                        cmd, pose}) {
      w.Write(1, p);
    }
    w.Write(2, gps);
    w.Close();
    EXPECT_EQ(w.message_count(), 11);
  }
  RobotLogReader r(path);
  EXPECT_EQ(r.metadata("world"), "flat");
  std::vector<LogMessage> all;
  while (auto m = r.Next()) all.push_back(*m);
  ASSERT_EQ(all.size(), 11u);
  // Ordered by run, then time.
  EXPECT_EQ(all[0].topic, "/imu");
  EXPECT_EQ(all.back().run, 2);
  const auto& g = std::get<GpsFix>(all.back().payload);
  EXPECT_EQ(g.east_m, 1.0 / 3.0);
  EXPECT_EQ(g.latitude_deg, 39.1);
  bool saw_frame = false;
  for (const auto& m : all) {
    if (const auto* f = std::get_if<StereoFrame>(&m.payload)) {
      const StereoFrame expected = MakeFrame(f->pair_index);
      EXPECT_EQ(f->left.data, expected.left.data) << "image bytes differ after PNG round trip";
      EXPECT_EQ(f->right.data, expected.right.data);
      EXPECT_EQ(f->model.X_VC.translation(), expected.model.X_VC.translation());
      EXPECT_EQ(m.topic, "/stereo/" + std::to_string(f->pair_index));
      saw_frame = true;
    }
    if (const auto* i = std::get_if<ImuSample>(&m.payload)) {
      EXPECT_EQ(i->accel_mps2, imu.accel_mps2);
      EXPECT_EQ(i->yaw_rad, imu.yaw_rad);
    }
    if (const auto* e = std::get_if<WheelEncoders>(&m.payload)) {
      EXPECT_EQ(e->right_ticks, -56);
    }
  }
  EXPECT_TRUE(saw_frame);
}

TEST_F(RobotLogTest, UnfinishedLogIsNeverAtThePath) {
  const std::string path = PathFor("unfinished.db");
  auto w = std::make_unique<RobotLogWriter>(path);
  w->Write(1, BumperState{0.1, false});
  EXPECT_FALSE(std::filesystem::exists(path)) << "the log appeared before it was closed";
  w->Close();
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST_F(RobotLogTest, MissingFileIsAClearError) {
  try {
    RobotLogReader r(PathFor("nope.db"));
    FAIL() << "no error for a missing file";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no such log file"));
  }
}

TEST_F(RobotLogTest, NonLogFileIsAClearError) {
  const std::string path = PathFor("text.db");
  std::ofstream(path) << "this is not a database\n";
  EXPECT_THROW(RobotLogReader r(path), ConfigError);
}

TEST_F(RobotLogTest, WrongVersionIsAClearError) {
  const std::string path = PathFor("version.db");
  {
    RobotLogWriter w(path);
    w.SetMetadata("format_version", "99");
    w.Close();
  }
  try {
    RobotLogReader r(path);
    FAIL() << "no error for version 99";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("version 99 is not supported"));
  }
}

TEST_F(RobotLogTest, CorruptMessageIsAClearError) {
  const std::string path = PathFor("corrupt.db");
  {
    RobotLogWriter w(path);
    w.Write(1, GpsFix{0.2, true, 1, 2, 3, 4, 5});
    w.Close();
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE messages SET data = x'0102'", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  RobotLogReader r(path);
  try {
    r.Next();
    FAIL() << "no error for a truncated message";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("corrupt message on /gps"));
  }
}

}  // namespace
}  // namespace lagr::tools
