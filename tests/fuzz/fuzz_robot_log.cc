// Fuzz target: the robot log reader (tools/log/robot_log.h) as `lagr replay`
// uses it: the metadata it checks, the course task, then every message in
// order. An input is one of two kinds:
//  - a SQLite file (it starts with SQLite's magic): written to a temporary
//    file and opened as a log, to try the reader on corrupt databases;
//  - otherwise a list of edits to a small valid log (made at start-up by
//    RobotLogWriter with one message of each type and the course task), each
//    [u8 op][u16 length, little-endian][length bytes]: op % 4 picks what to do
//    (0 replace message op/4 % 12's bytes, 1 add a message of that type in run
//    op/4 % 4, 2 set metadata key op/4 % 16, 3 rename topic op/4 % 12's type),
//    the bytes are the new value. Edited message bytes reach the message
//    decoders, which a mutated database file almost never does.
// Seeds: tests/fuzz/corpus/robot_log/ (the log itself, and one edit a message
// type holding the message's valid bytes); LAGR_FUZZ_WRITE_SEEDS=DIR writes
// them again (docs/fuzzing.md).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <sqlite3.h>

#include "tests/fuzz/fuzz_contract.h"
#include "tools/common/atomic_file.h"
#include "tools/log/robot_log.h"

namespace lagr::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr char kSqliteMagic[] = "SQLite format 3";  // and its NUL: 16 bytes
constexpr int kMessageTypes = 12;
const char* const kMetadataKeys[16] = {"format",          "format_version",      "serialization_format",
                                       "mode",            "stereo_mode",         "task.start_pose",
                                       "task.goal_W_m",   "task.goal_tolerance_m", "task.time_limit_s",
                                       "task.seed",       "task.area_min_W_m",   "task.area_max_W_m",
                                       "task.geofence_m", "learner_output_digest", "vehicle_yaml",
                                       "planner_yaml"};

struct Paths {
  std::string dir, work;
  std::string template_bytes;  // the valid log, as a file's bytes
};

Paths& State() {
  static Paths paths;
  return paths;
}

StereoFrame TinyFrame(int pair) {
  StereoFrame f;
  f.t_s = 1.5;
  f.pair_index = pair;
  f.model.intrinsics = {4, 2, 3.0, 3.0, 2.0, 1.0};
  f.model.baseline_m = 0.12;
  for (ImageRgb8* img : {&f.left, &f.right}) {
    img->width = 4;
    img->height = 2;
    img->data.assign(4 * 2 * 3, static_cast<uint8_t>(40 + pair));
  }
  f.ideal_depth_m.width = 4;
  f.ideal_depth_m.height = 2;
  f.ideal_depth_m.data.assign(8, 3.0f);
  return f;
}

// One message of each type, in the order of the log's message ids 1..12.
void WriteTemplate(const std::string& path) {
  tools::RobotLogWriter w(path);
  w.SetMetadata("mode", "learn");
  w.SetMetadata("stereo_mode", "sgbm");
  w.SetCourseTask(CourseTask{});
  w.Write(1, RobotInput{RunStart{0.0, 1, true}});
  w.Write(1, RobotInput{GpsFix{0.1, true, 39.1, -77.2, 1.0, 2.0, 0.5}});
  ImuSample imu;
  imu.t_s = 0.2;
  imu.accel_mps2 = {0.0, 0.0, 9.81};
  w.Write(1, RobotInput{imu});
  w.Write(1, RobotInput{WheelEncoders{0.3, 100, 102, 512, 0.2}});
  w.Write(1, RobotInput{IrRanges{0.4, 1.5, 2.0, 3.0}});
  w.Write(1, RobotInput{BumperState{0.5, false}});
  w.Write(1, RobotInput{MotorState{0.6, 1.0, 1.1, 0.05}});
  w.Write(1, RobotInput{CameraTick{1.5, {TinyFrame(0), TinyFrame(1)}}});
  w.Write(1, RobotInput{ControlTick{1.6}});
  w.Write(1, RobotOutput{WheelCommand{1.6, 0.5, 0.4}});
  PoseEstimate pose;
  pose.t_s = 1.6;
  w.Write(1, RobotOutput{pose});
  w.Write(1, RobotInput{RunEnd{2.0, 1}});
  w.Close();
}

// Runs `sql` with ?1 = key (an int, or text when key_text is given), ?2 = the
// bytes (a blob, cast to text where the column is text) and ?3 = run.
void Exec(sqlite3* db, const char* sql, int key, const char* key_text, const std::string& bytes, int run = 0) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) != SQLITE_OK) std::abort();
  if (key_text != nullptr) {
    sqlite3_bind_text(st, 1, key_text, -1, SQLITE_STATIC);
  } else {
    sqlite3_bind_int(st, 1, key);
  }
  sqlite3_bind_blob(st, 2, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  sqlite3_bind_int(st, 3, run);
  sqlite3_step(st);
  sqlite3_finalize(st);
}

// Applies the edits to the template, in a fresh copy at `path`.
void EditTemplate(const uint8_t* data, size_t size, const std::string& path) {
  WriteFileAtomically(path, std::string_view(State().template_bytes));
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) std::abort();
  // One transaction, no journal, no syncing: a scratch copy needs no durability.
  sqlite3_exec(db, "PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; BEGIN", nullptr, nullptr, nullptr);
  for (size_t i = 0; i + 3 <= size;) {
    const int op = data[i];
    const size_t length = std::min<size_t>(data[i + 1] | (data[i + 2] << 8), size - i - 3);
    const std::string bytes(reinterpret_cast<const char*>(data + i + 3), length);
    i += 3 + length;
    const int message = (op / 4) % kMessageTypes + 1;
    switch (op % 4) {
      case 0: Exec(db, "UPDATE messages SET data = ?2 WHERE id = ?1", message, nullptr, bytes); break;
      case 1:
        Exec(db, "INSERT INTO messages(topic_id, run, timestamp, data) VALUES(?1, ?3, 0, ?2)", message, nullptr, bytes,
             (op / 4) % 4);
        break;
      case 2:
        Exec(db, "INSERT OR REPLACE INTO metadata(key, value) VALUES(?1, CAST(?2 AS TEXT))", 0,
             kMetadataKeys[(op / 4) % 16], bytes);
        break;
      default: Exec(db, "UPDATE topics SET type = CAST(?2 AS TEXT) WHERE id = ?1", message, nullptr, bytes); break;
    }
  }
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(db);
}

// What `lagr replay` reads, in its order.
void ReadLog(const std::string& path) {
  tools::RobotLogReader log(path);
  (void)log.MetadataChoice("mode", {"learn", "geometry", "oracle"});
  (void)log.MetadataChoice("stereo_mode", {"sgbm", "ideal"});
  (void)log.ReadCourseTask();
  (void)log.metadata("learner_output_digest");
  while (log.Next()) {
  }
}

// The seeds: the template log itself, and one edit per message type that puts
// back its own valid bytes.
void WriteSeeds(const std::string& dir) {
  fs::create_directories(dir);
  WriteFileAtomically(dir + "/log.db", std::string_view(State().template_bytes));
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(State().work.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) std::abort();
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "SELECT m.id, t.type, m.data FROM messages m JOIN topics t ON t.id = m.topic_id ORDER BY m.id",
                     -1, &st, nullptr);
  while (sqlite3_step(st) == SQLITE_ROW) {
    const int id = sqlite3_column_int(st, 0);
    const std::string type = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
    const auto* blob = static_cast<const char*>(sqlite3_column_blob(st, 2));
    const int n = sqlite3_column_bytes(st, 2);
    std::string edit;
    edit += static_cast<char>(4 * (id - 1));  // op 0: replace message `id`
    edit += static_cast<char>(n & 0xff);
    edit += static_cast<char>((n >> 8) & 0xff);
    edit.append(blob, static_cast<size_t>(n));
    WriteFileAtomically(fmt::format("{}/edit_{:02d}_{}", dir, id, type), std::string_view(edit));
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
}

}  // namespace
}  // namespace lagr::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace lagr::fuzz;
  Paths& p = State();
  p.dir = fmt::format("{}/lagr_fuzz_robot_log_{}", fs::temp_directory_path().string(), getpid());
  fs::create_directories(p.dir);
  p.work = p.dir + "/work.db";
  WriteTemplate(p.work);
  p.template_bytes = lagr::ReadFileToString(p.work);
  if (const char* seeds = std::getenv("LAGR_FUZZ_WRITE_SEEDS")) {
    WriteSeeds(seeds);
    std::exit(0);
  }
  std::atexit([] { fs::remove_all(State().dir); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lagr::fuzz;
  const std::string& work = State().work;
  if (size >= sizeof(kSqliteMagic) && std::memcmp(data, kSqliteMagic, sizeof(kSqliteMagic)) == 0) {
    lagr::WriteFileAtomically(work, std::string_view(reinterpret_cast<const char*>(data), size));
  } else {
    EditTemplate(data, size, work);
  }
  ExpectOnlyConfigErrors("RobotLogReader", [&] { ReadLog(work); });
  return 0;
}
