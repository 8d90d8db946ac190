// RobotLog: a recording of everything the onboard software received (images,
// navigation sensors, bumpers) and everything it sent (wheel commands), in a
// SQLite database laid out like rosbag2's sqlite3 storage: one row per message
// with its topic and simulation time. `lagr replay` feeds it back through the
// onboard software without the simulator. Schema and encoding: docs/logs.md.
//
// Images are stored PNG-compressed (lossless, so replay is bit-exact); every
// other field is stored bit-exactly (doubles as IEEE-754 bits).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/sensor_msgs.h"

struct sqlite3;
struct sqlite3_stmt;

namespace lagr::tools {

using LogPayload = std::variant<GpsFix, ImuSample, WheelEncoders, IrRanges, BumperState, MotorState,
                                StereoFrame, WheelCommand, PoseEstimate>;

struct LogMessage {
  int run = 1;          // 1-based run of the course
  std::string topic;    // e.g. "/gps", "/stereo/0"
  double t_s = 0.0;     // simulation time
  LogPayload payload;
};

// The topic name and type name a payload is logged under.
std::string TopicOf(const LogPayload& payload);
std::string TypeNameOf(const LogPayload& payload);

inline constexpr int kRobotLogFormatVersion = 1;

// Writes a log. Messages go to `path`.partial; Close() commits and renames it
// to `path`, so an interrupted run never leaves a half-written log at `path`.
class RobotLogWriter {
 public:
  explicit RobotLogWriter(const std::string& path);
  ~RobotLogWriter();  // closes (commits) if Close() was not called
  RobotLogWriter(const RobotLogWriter&) = delete;
  RobotLogWriter& operator=(const RobotLogWriter&) = delete;

  void SetMetadata(const std::string& key, const std::string& value);
  void Write(int run, const LogPayload& payload);
  void Close();
  int64_t message_count() const { return message_count_; }

 private:
  int TopicId(const LogPayload& payload);

  std::string path_;
  std::string partial_path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::vector<std::pair<std::string, int>> topics_;
  int64_t message_count_ = 0;
};

// Reads a log in insertion order: the order the onboard software received the
// messages in (time stamps never decrease along it within a run). A file that is not a lagr log,
// has another format version, or holds a corrupt message throws ConfigError
// naming the file.
class RobotLogReader {
 public:
  explicit RobotLogReader(const std::string& path);
  ~RobotLogReader();
  RobotLogReader(const RobotLogReader&) = delete;
  RobotLogReader& operator=(const RobotLogReader&) = delete;

  std::optional<std::string> metadata(const std::string& key) const;
  // The next message, or nullopt at the end.
  std::optional<LogMessage> Next();

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* select_ = nullptr;
};

}  // namespace lagr::tools
