#include "tools/log/robot_log.h"

#include <cstdio>
#include <csignal>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tools/common/config_error.h"
#include "tools/common/io_error.h"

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
  const CameraTick tick{1.2, {MakeFrame(0), MakeFrame(1)}};
  {
    RobotLogWriter w(path);
    w.SetMetadata("world", "flat");
    for (const RobotInput& m : std::vector<RobotInput>{RunStart{0.0, 1, false}, imu, enc, ir, gps, bump, motor, tick,
                                                        ControlTick{0.4}}) {
      w.Write(1, m);
    }
    w.Write(1, RobotOutput{cmd});
    w.Write(1, RobotOutput{pose});
    w.Write(1, RobotInput{RunEnd{0.45, 1}});
    w.Write(2, RobotInput{gps});
    w.Close();
    EXPECT_EQ(w.message_count(), 13);
  }
  RobotLogReader r(path);
  EXPECT_EQ(r.metadata("world"), "flat");
  std::vector<LogMessage> all;
  while (auto m = r.Next()) all.push_back(*m);
  ASSERT_EQ(all.size(), 13u);
  // In the order written.
  EXPECT_EQ(all[0].topic, "/run_start");
  EXPECT_FALSE(std::get<RunStart>(std::get<RobotInput>(all[0].payload)).stereo_enabled);
  EXPECT_EQ(all[1].topic, "/imu");
  EXPECT_EQ(all[8].topic, "/control_tick");
  EXPECT_EQ(all[9].topic, "/cmd_wheels");
  EXPECT_EQ(all[10].topic, "/pose_estimate");
  EXPECT_EQ(all[11].topic, "/run_end");
  EXPECT_EQ(all.back().run, 2);
  const auto& g = std::get<GpsFix>(std::get<RobotInput>(all.back().payload));
  EXPECT_EQ(g.east_m, 1.0 / 3.0);
  EXPECT_EQ(g.latitude_deg, 39.1);
  const auto& c = std::get<WheelCommand>(std::get<RobotOutput>(all[9].payload));
  EXPECT_EQ(c.right_mps, -1.0);
  EXPECT_EQ(std::get<PoseEstimate>(std::get<RobotOutput>(all[10].payload)).X_WV.translation(), pose.X_WV.translation());
  const auto& t = std::get<CameraTick>(std::get<RobotInput>(all[7].payload));
  EXPECT_EQ(all[7].topic, "/cameras");
  ASSERT_EQ(t.frames.size(), 2u);
  for (const StereoFrame& f : t.frames) {
    const StereoFrame expected = MakeFrame(f.pair_index);
    EXPECT_EQ(f.left.data, expected.left.data) << "image bytes differ after PNG round trip";
    EXPECT_EQ(f.right.data, expected.right.data);
    EXPECT_EQ(f.model.X_VC.translation(), expected.model.X_VC.translation());
  }
  const auto& i = std::get<ImuSample>(std::get<RobotInput>(all[1].payload));
  EXPECT_EQ(i.accel_mps2, imu.accel_mps2);
  EXPECT_EQ(i.yaw_rad, imu.yaw_rad);
  EXPECT_EQ(std::get<WheelEncoders>(std::get<RobotInput>(all[2].payload)).right_ticks, -56);
}

TEST_F(RobotLogTest, CourseTaskRoundTripsExactly) {
  const std::string path = PathFor("task.db");
  CourseTask task;
  task.X_WV_start.translation() = Eigen::Vector3d(-20.5, 1.0 / 3.0, 0.4);
  task.X_WV_start.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  task.goal_W_m = {12.25, -0.1};
  task.goal_tolerance_m = 1.5;
  task.time_limit_s = 450.0;
  task.seed = 18446744073709551557ULL;
  task.area_min_W_m = {-30, -20};
  task.area_max_W_m = {40, 25.5};
  task.geofence_m = 0.75;
  {
    RobotLogWriter w(path);
    w.SetCourseTask(task);
    w.Close();
  }
  const CourseTask back = RobotLogReader(path).ReadCourseTask();
  EXPECT_EQ(back.X_WV_start.matrix(), task.X_WV_start.matrix());
  EXPECT_EQ(back.goal_W_m, task.goal_W_m);
  EXPECT_EQ(back.goal_tolerance_m, task.goal_tolerance_m);
  EXPECT_EQ(back.time_limit_s, task.time_limit_s);
  EXPECT_EQ(back.seed, task.seed);
  EXPECT_EQ(back.area_min_W_m, task.area_min_W_m);
  EXPECT_EQ(back.area_max_W_m, task.area_max_W_m);
  EXPECT_EQ(back.geofence_m, task.geofence_m);
}

TEST_F(RobotLogTest, UnfinishedLogIsNeverAtThePath) {
  const std::string path = PathFor("unfinished.db");
  auto w = std::make_unique<RobotLogWriter>(path);
  w->Write(1, RobotInput{BumperState{0.1, false}});
  EXPECT_FALSE(std::filesystem::exists(path)) << "the log appeared before it was closed";
  w->Close();
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

// A log that cannot be created or put in place is an output failure (IoError,
// exit status 5), not bad input, and names the file.
TEST_F(RobotLogTest, ALogThatCannotBeCreatedOrRenamedIsAnIoErrorNamingIt) {
  // Folders where the log and its partial file go (PathFor removes files only).
  const std::string dir = ::testing::TempDir() + "/robot_log_test_io";
  std::filesystem::remove_all(dir);
  const std::string blocked = dir + "/blocked.db";
  std::filesystem::create_directories(blocked + ".partial/x");
  try {
    RobotLogWriter w(blocked);
    FAIL() << "a log was created where a folder stands";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(blocked + ".partial: "));
  }
  const std::string taken = dir + "/taken.db";
  std::filesystem::create_directories(taken + "/x");
  RobotLogWriter w(taken);
  w.Write(1, RobotInput{BumperState{0.1, false}});
  try {
    w.Close();
    FAIL() << "the finished log was renamed over a folder";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(taken + ": cannot rename the finished log into place: "));
  }
  std::filesystem::remove_all(dir);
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
    w.Write(1, RobotInput{GpsFix{0.2, true, 1, 2, 3, 4, 5}});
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

// A writer whose process is killed (SIGKILL, no Close, no destructor) leaves
// no log under the final name, and a partial file that reads back up to its
// last commit (a camera tick or a run end): docs/logs.md.
TEST(RobotLogKillTest, AKilledWritersPartialLogReadsBackToItsLastCommit) {
  const std::string dir = ::testing::TempDir() + "/robot_log_kill_test";
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/robot_log.db";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RobotLogWriter w(path);
    w.Write(1, RobotInput{RunStart{0.0, 1, true}});
    w.Write(1, RobotInput{GpsFix{0.2, true, 39.1, -77.2, 1.0, 2.0, 0.7}});
    w.Write(1, RobotInput{RunEnd{5.0, 1}});  // committed here
    w.Write(2, RobotInput{RunStart{5.25, 2, true}});
    w.Write(2, RobotInput{CameraTick{5.5, {}}});  // and here
    w.Write(2, RobotInput{GpsFix{5.7, true, 39.1, -77.2, 3.0, 4.0, 0.7}});  // not committed
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  EXPECT_FALSE(std::filesystem::exists(path));
  ASSERT_TRUE(std::filesystem::exists(path + ".partial"));
  RobotLogReader r(path + ".partial");
  std::vector<std::string> topics;
  while (auto m = r.Next()) topics.push_back(m->topic);
  EXPECT_THAT(topics, ::testing::ElementsAre("/run_start", "/gps", "/run_end", "/run_start", "/cameras"));
  // A new writer into the folder starts clean: the stale WAL is not replayed into it.
  {
    RobotLogWriter w(path);
    w.Write(1, RobotInput{RunStart{0.0, 1, true}});
    w.Close();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial-wal"));
  RobotLogReader again(path);
  int n = 0;
  while (again.Next()) ++n;
  EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace lagr::tools
