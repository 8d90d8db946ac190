// RobotLog: a recording of a course as the robot lived it: its input stream
// (vehicle/interface/robot_stream.h: run starts and ends, navigation readings,
// camera ticks, control ticks) and its outputs (wheel commands and pose
// estimates), with the course task and the configuration as metadata. SQLite,
// laid out like rosbag2's sqlite3 storage: one row per message with its topic,
// run and simulation time, in the order the robot received or sent it.
// `lagr replay` feeds the input stream back through the onboard software with
// nothing else: no world file, no simulator. Schema and encoding: docs/logs.md.
//
// Images are stored PNG-compressed (lossless, so replay is bit-exact); every
// other field is stored bit-exactly (doubles as IEEE-754 bits, metadata
// numbers as hex floats).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "vehicle/interface/course_task.h"
#include "vehicle/interface/robot_stream.h"

struct sqlite3;
struct sqlite3_stmt;

namespace lagr::tools {

struct LogMessage {
  int run = 1;          // 1-based run of the course
  std::string topic;    // e.g. "/gps", "/cameras"
  double t_s = 0.0;     // simulation time
  std::variant<RobotInput, RobotOutput> payload;
};

// The topic and type name a message is logged under.
std::string TopicOf(const RobotInput& message);
std::string TopicOf(const RobotOutput& message);

// 2: the input stream with explicit run, camera-tick and control-tick
// messages, and the course task in the metadata (a replay needs no world file).
inline constexpr int kRobotLogFormatVersion = 2;

// Writes a log. Messages go to `path`.partial; Close() commits and renames it
// to `path`, so an interrupted run never leaves a half-written log at `path`.
// Until then the partial file is a SQLite write-ahead-log database committed
// after every camera tick and run end: if the process is killed, `path`.partial
// (with its -wal and -shm files beside it) reads back up to the last commit.
class RobotLogWriter {
 public:
  explicit RobotLogWriter(const std::string& path);
  ~RobotLogWriter();  // closes (commits) if Close() was not called
  RobotLogWriter(const RobotLogWriter&) = delete;
  RobotLogWriter& operator=(const RobotLogWriter&) = delete;

  void SetMetadata(const std::string& key, const std::string& value);
  // Numbers as comma-separated hex floats (exact).
  void SetMetadataNumbers(const std::string& key, std::span<const double> values);
  // The task under task.* keys (docs/logs.md).
  void SetCourseTask(const CourseTask& task);
  void Write(int run, const RobotInput& message);
  void Write(int run, const RobotOutput& message);
  // Makes everything written so far durable against the process dying (Write
  // calls it after camera ticks and run ends).
  void Commit();
  void Close();
  int64_t message_count() const { return message_count_; }

 private:
  int TopicId(const std::string& topic, const std::string& type);
  void Insert(int run, const std::string& topic, const std::string& type, double t_s, const std::vector<uint8_t>& data);

  std::string path_;
  std::string partial_path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::vector<std::pair<std::string, int>> topics_;
  int64_t message_count_ = 0;
};

// Reads a log in insertion order: the order the robot received and sent the
// messages. A file that is not a lagr log, has another format version, holds a
// corrupt message or a bad metadata value throws ConfigError naming the file
// (and the key and the value).
class RobotLogReader {
 public:
  explicit RobotLogReader(const std::string& path);
  ~RobotLogReader();
  RobotLogReader(const RobotLogReader&) = delete;
  RobotLogReader& operator=(const RobotLogReader&) = delete;

  const std::string& path() const { return path_; }
  std::optional<std::string> metadata(const std::string& key) const;
  // The value of a key that must be there.
  std::string RequireMetadata(const std::string& key) const;
  // A finite number (decimal or hex float) / a whole number in T's range.
  double MetadataDouble(const std::string& key) const;
  uint64_t MetadataUint64(const std::string& key) const;
  // Exactly `count` comma-separated finite numbers.
  std::vector<double> MetadataDoubles(const std::string& key, std::size_t count) const;
  // One of `allowed`.
  std::string MetadataChoice(const std::string& key, const std::vector<std::string>& allowed) const;
  CourseTask ReadCourseTask() const;

  // The next message, or nullopt at the end.
  std::optional<LogMessage> Next();

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* select_ = nullptr;
};

}  // namespace lagr::tools
