// A corrupt or hand-edited robot log's metadata (tools/log/robot_log.h): every
// number and name the replay reads back is checked, and a bad one is a
// ConfigError naming the log file, the key and the value, which `lagr replay`
// prints with exit status 2. Each test writes a small well-formed log with the
// metadata the course runner writes (tools/course/log_recorder.cc), then edits one
// value in the database as a person with sqlite3 would.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "tools/replay/replay.h"
#include "tools/log/robot_log.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// task.start_pose as the writer stores it: 12 hex floats, 3x4 X_WV row by row.
std::string StartPoseText(int numbers = 12) {
  const double m[12] = {1.0, 0.0, 0.0, -20.5, 0.0, 1.0, 0.0, 3.25, 0.0, 0.0, 1.0, 0.4};
  std::string text;
  for (int i = 0; i < numbers; ++i) text += fmt::format("{}{:a}", i == 0 ? "" : ",", m[i]);
  return text;
}

class ReplayMetadataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/replay_metadata_test/" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    log_path_ = dir_ + "/robot_log.db";
    const std::string src = LAGR_SOURCE_DIR;
    RobotLogWriter w(log_path_);
    w.SetMetadata("world", "quick");
    w.SetMetadata("mode", "learn");
    w.SetMetadata("components", "memory,appearance,far,probing,experience");
    CourseTask task;
    task.X_WV_start.translation() = Eigen::Vector3d(-20.5, 3.25, 0.4);
    task.goal_W_m = {20, 0};
    task.area_min_W_m = {-30, -15};
    task.area_max_W_m = {30, 15};
    task.seed = 7;
    w.SetCourseTask(task);
    w.SetMetadata("vehicle_yaml", ReadFileToString(src + "/vehicle/lagr.yaml"));
    w.SetMetadata("planner_yaml", ReadFileToString(src + "/planner/planner.yaml"));
    w.SetMetadata("stereo_mode", "sgbm");
    w.Write(1, RobotInput{RunStart{0.0, 1, true}});
    w.Write(1, RobotInput{GpsFix{0.2, true, 39.1, -77.2, -20.5, 3.25, 0.7}});
    w.Write(1, RobotInput{RunEnd{61.0, 1}});
    w.Write(2, RobotInput{RunStart{61.25, 2, false}});
    w.Write(2, RobotInput{GpsFix{61.45, true, 39.1, -77.2, -20.5, 3.25, 0.7}});
    w.Write(2, RobotInput{RunEnd{70.0, 2}});
    w.Close();
  }

  // Replaces one metadata value in the closed log, outside the writer.
  void EditMetadata(const std::string& key, const std::string& value) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(log_path_.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* st = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db, "UPDATE metadata SET value = ? WHERE key = ?", -1, &st, nullptr), SQLITE_OK);
    sqlite3_bind_text(st, 1, value.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 2, key.c_str(), -1, SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
    EXPECT_EQ(sqlite3_changes(db), 1) << "no metadata key " << key << " in the test log";
    sqlite3_finalize(st);
    sqlite3_close(db);
  }

  // Runs one SQL statement on the closed log.
  void Sql(const std::string& statement) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(log_path_.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, statement.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << statement;
    sqlite3_close(db);
  }

  ReplayOptions Options() const {
    ReplayOptions o;
    o.log_path = log_path_;
    o.out_dir = dir_ + "/replay";
    return o;
  }

  std::string dir_;
  std::string log_path_;
};

// The base log is valid, so the errors below come from the one edited value.
TEST_F(ReplayMetadataTest, TheUneditedLogReplays) {
  const ReplayReport r = ReplayLog(Options());
  EXPECT_EQ(r.messages, 6);
  EXPECT_EQ(r.runs, 2);
  EXPECT_FALSE(r.digest.empty());
  EXPECT_TRUE(fs::exists(dir_ + "/replay/replay.json"));
}

// A log written before the components were switches has only the mode: the
// replay runs that preset's components.
TEST_F(ReplayMetadataTest, ALogWithoutComponentsRunsItsPresets) {
  Sql("DELETE FROM metadata WHERE key = 'components'");
  EditMetadata("mode", "learn-no-far");
  ReplayLog(Options());
  const std::string json = ReadFileToString(dir_ + "/replay/replay.json");
  EXPECT_THAT(json, HasSubstr("\"components\": \"memory,appearance,probing,experience\"")) << json;
  EditMetadata("mode", "custom");
  EXPECT_THROW(ReplayLog(Options()), ConfigError) << "a custom mode names its components";
}

TEST_F(ReplayMetadataTest, AnAblatedLogReplaysWithItsComponents) {
  EditMetadata("mode", "custom");
  EditMetadata("components", "memory,far");
  ReplayLog(Options());
  const std::string json = ReadFileToString(dir_ + "/replay/replay.json");
  EXPECT_THAT(json, HasSubstr("\"mode\": \"custom\"")) << json;
  EXPECT_THAT(json, HasSubstr("\"components\": \"memory,far\"")) << json;
}

// A run started from `lagr course --models` is replayed from the same models or not at all.
TEST_F(ReplayMetadataTest, ALogOfARunStartedFromModelsNeedsThem) {
  Sql("INSERT INTO metadata(key, value) VALUES ('models_digest', '0123456789abcdef')");
  try {
    ReplayLog(Options());
    ADD_FAILURE() << "replayed without the models";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the live run started from learner models (metadata models_digest "
                                    "0123456789abcdef); pass the same file with --models"));
  }
}

struct BadValue {
  std::string key;
  std::string value;
  std::string expected;  // the message after "LOG: "
};

TEST_F(ReplayMetadataTest, EachBadValueIsAConfigErrorNamingFileKeyAndValue) {
  const std::string pose = StartPoseText();
  const std::string pose_with_word = pose.substr(0, pose.rfind(',')) + ",zz";
  const std::vector<BadValue> cases = {
      {"task.time_limit_s", "x", "metadata task.time_limit_s ('x') is not a number"},
      {"task.goal_tolerance_m", "", "metadata task.goal_tolerance_m ('') is not a number"},
      {"task.goal_tolerance_m", "0x1p+0s", "metadata task.goal_tolerance_m ('0x1p+0s') is not a number"},
      {"task.geofence_m", "nan", "metadata task.geofence_m ('nan') is not a finite number"},
      {"task.start_pose", pose_with_word, "metadata task.start_pose ('" + pose_with_word + "'): 'zz' is not a number"},
      {"task.start_pose", StartPoseText(11),
       "metadata task.start_pose ('" + StartPoseText(11) + "') has 11 numbers, expected 12"},
      {"task.goal_W_m", "0x1p+0,x", "metadata task.goal_W_m ('0x1p+0,x'): 'x' is not a number"},
      {"task.goal_W_m", "0x1p+0,", "metadata task.goal_W_m ('0x1p+0,'): '' is not a number"},
      {"task.seed", "12abc", "metadata task.seed ('12abc') is not a whole number"},
      {"task.seed", "-1", "metadata task.seed ('-1') is not a whole number"},
      {"task.goal_tolerance_m", "-0x1p+0", "metadata task.*: the course task is not valid"},
      {"mode", "learner",
       "metadata mode ('learner') is not one of geometry, memory, learn, learn-no-memory, learn-no-appearance, "
       "learn-no-far, learn-no-probing, learn-no-experience, oracle, custom"},
      {"stereo_mode", "idea", "metadata stereo_mode ('idea') is not one of sgbm, ideal"},
      {"components", "memory,fast", "metadata components 'memory,fast': 'fast' is not one of memory"},
      {"components", "memory,far", "metadata components ('memory,far') do not match metadata mode ('learn'): "
                                   "they are mode custom's"},
  };
  for (const BadValue& c : cases) {
    SetUp();
    EditMetadata(c.key, c.value);
    try {
      ReplayLog(Options());
      ADD_FAILURE() << c.key << " = '" << c.value << "' was accepted";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(log_path_ + ": " + c.expected)) << c.key << " = '" << c.value << "'";
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.key << " = '" << c.value << "' threw a non-ConfigError: " << e.what();
    }
  }
}

// `lagr replay` on such a log: the message on stderr and exit status 2, not a crash.
TEST_F(ReplayMetadataTest, LagrReplayExitsTwoWithTheMessage) {
  EditMetadata("task.time_limit_s", "x");
  const std::string err_path = dir_ + "/stderr.txt";
  const std::string command = fmt::format("'{}/bin/lagr' replay '{}' --out '{}/replay' >/dev/null 2>'{}'",
                                          LAGR_BINARY_DIR, log_path_, dir_, err_path);
  const int raw = std::system(command.c_str());
  const std::string err = fs::exists(err_path) ? ReadFileToString(err_path) : "";
  ASSERT_TRUE(WIFEXITED(raw)) << "lagr replay did not exit normally; stderr:\n" << err;
  EXPECT_EQ(WEXITSTATUS(raw), 2) << "stderr:\n" << err;
  EXPECT_EQ(err, "lagr: " + log_path_ + ": metadata task.time_limit_s ('x') is not a number\n");
}

}  // namespace
}  // namespace lagr::tools
