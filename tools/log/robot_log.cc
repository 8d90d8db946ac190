#include "tools/log/robot_log.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <type_traits>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sqlite3.h>

#include "tools/common/atomic_file.h"
#include "tools/common/byte_codec.h"
#include "tools/common/config_error.h"
#include "tools/common/io_error.h"

namespace lagr::tools {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE metadata(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL,
                    serialization_format TEXT NOT NULL);
CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
                      run INTEGER NOT NULL, timestamp INTEGER NOT NULL, data BLOB NOT NULL);
CREATE INDEX messages_run_timestamp ON messages(run, timestamp);
)sql";

constexpr const char* kSerializationFormat = "lagr-binary-2";

// The writer's SQLite calls: a failure there is an output that cannot be
// written (IoError), not bad input.
struct Sqlite {
  static void Check(sqlite3* db, int rc, const std::string& path, const char* what) {
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) {
      throw IoError(fmt::format("{}: {}: {}", path, what, db ? sqlite3_errmsg(db) : sqlite3_errstr(rc)));
    }
  }
  static void Exec(sqlite3* db, const std::string& sql, const std::string& path) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      throw IoError(fmt::format("{}: {}", path, msg));
    }
  }
};

// ---- payload encoding (bit-exact) -------------------------------------------

void PutPose(ByteWriter& w, const Eigen::Isometry3d& X) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) w.Put(X.matrix()(r, c));
}
Eigen::Isometry3d GetPose(ByteReader& r) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 4; ++c) X.matrix()(i, c) = r.Get<double>();
  return X;
}
void PutVec3(ByteWriter& w, const Eigen::Vector3d& v) {
  w.Put(v.x());
  w.Put(v.y());
  w.Put(v.z());
}
Eigen::Vector3d GetVec3(ByteReader& r) {
  const double x = r.Get<double>();
  const double y = r.Get<double>();
  const double z = r.Get<double>();
  return {x, y, z};
}

// A camera tick holds at most this many frames, an image at most this many
// pixels a side: a corrupt count must not allocate without bound.
constexpr uint32_t kMaxFramesPerTick = 16;
constexpr int32_t kMaxImageSidePx = 8192;

int32_t GetImageSide(ByteReader& r) {
  const int32_t v = r.Get<int32_t>();
  if (v < 0 || v > kMaxImageSidePx) throw std::out_of_range(fmt::format("image side of {} px", v));
  return v;
}

void PutImage(ByteWriter& w, const ImageRgb8& img) {
  w.Put<int32_t>(img.width);
  w.Put<int32_t>(img.height);
  if (img.width == 0 || img.height == 0) return;
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uint8_t> png;
  cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 1});
  w.PutBytes(png);
}
// Whether a PNG says it is width x height (its IHDR chunk, first after the
// signature): checked before decoding, so a corrupt log cannot make the
// decoder allocate for an image larger than the message's.
bool PngIsOfSize(const std::vector<uint8_t>& png, int32_t width, int32_t height) {
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 24 || std::memcmp(png.data(), kSignature, 8) != 0 || std::memcmp(png.data() + 12, "IHDR", 4) != 0) {
    return false;
  }
  const auto big_endian = [&](std::size_t at) {
    return static_cast<uint32_t>(png[at]) << 24 | static_cast<uint32_t>(png[at + 1]) << 16 |
           static_cast<uint32_t>(png[at + 2]) << 8 | static_cast<uint32_t>(png[at + 3]);
  };
  return big_endian(16) == static_cast<uint32_t>(width) && big_endian(20) == static_cast<uint32_t>(height);
}

ImageRgb8 GetImage(ByteReader& r) {
  ImageRgb8 img;
  img.width = GetImageSide(r);
  img.height = GetImageSide(r);
  if (img.width == 0 || img.height == 0) return img;
  const std::vector<uint8_t> png = r.GetBytes();
  if (!PngIsOfSize(png, img.width, img.height)) throw std::out_of_range("corrupt image");
  cv::Mat bgr = cv::imdecode(png, cv::IMREAD_COLOR);
  if (bgr.empty() || bgr.cols != img.width || bgr.rows != img.height) throw std::out_of_range("corrupt image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  img.data.assign(rgb.data, rgb.data + rgb.total() * 3);
  return img;
}

void PutFrame(ByteWriter& w, const StereoFrame& m) {
  w.Put(m.t_s); w.Put<int32_t>(m.pair_index);
  const PinholeIntrinsics& k = m.model.intrinsics;
  w.Put<int32_t>(k.width); w.Put<int32_t>(k.height);
  w.Put(k.fx_px); w.Put(k.fy_px); w.Put(k.cx_px); w.Put(k.cy_px);
  w.Put(m.model.baseline_m); PutPose(w, m.model.X_VC);
  PutImage(w, m.left); PutImage(w, m.right);
  w.Put<int32_t>(m.ideal_depth_m.width); w.Put<int32_t>(m.ideal_depth_m.height);
  w.PutVector(m.ideal_depth_m.data);
}
StereoFrame GetFrame(ByteReader& r) {
  StereoFrame m; m.t_s = r.Get<double>(); m.pair_index = r.Get<int32_t>();
  PinholeIntrinsics& k = m.model.intrinsics;
  k.width = GetImageSide(r); k.height = GetImageSide(r);
  k.fx_px = r.Get<double>(); k.fy_px = r.Get<double>(); k.cx_px = r.Get<double>(); k.cy_px = r.Get<double>();
  m.model.baseline_m = r.Get<double>(); m.model.X_VC = GetPose(r);
  m.left = GetImage(r); m.right = GetImage(r);
  m.ideal_depth_m.width = GetImageSide(r); m.ideal_depth_m.height = GetImageSide(r);
  m.ideal_depth_m.data = r.GetVector<float>();
  if (m.ideal_depth_m.data.size() != static_cast<std::size_t>(m.ideal_depth_m.width) * m.ideal_depth_m.height)
    throw std::out_of_range("ideal depth size does not match its width x height");
  return m;
}

// Each message type's name (the topics table's type column) and topic.
template <typename T>
struct LogType;
#define LAGR_LOG_TYPE(T, TOPIC)                  \
  template <>                                    \
  struct LogType<T> {                            \
    static constexpr const char* kName = #T;     \
    static constexpr const char* kTopic = TOPIC; \
  }
LAGR_LOG_TYPE(RunStart, "/run_start");
LAGR_LOG_TYPE(GpsFix, "/gps");
LAGR_LOG_TYPE(ImuSample, "/imu");
LAGR_LOG_TYPE(WheelEncoders, "/encoders");
LAGR_LOG_TYPE(IrRanges, "/ir");
LAGR_LOG_TYPE(BumperState, "/bumper");
LAGR_LOG_TYPE(MotorState, "/motor");
LAGR_LOG_TYPE(CameraTick, "/cameras");
LAGR_LOG_TYPE(ControlTick, "/control_tick");
LAGR_LOG_TYPE(RunEnd, "/run_end");
LAGR_LOG_TYPE(WheelCommand, "/cmd_wheels");
LAGR_LOG_TYPE(PoseEstimate, "/pose_estimate");
#undef LAGR_LOG_TYPE

struct Encoder {
  ByteWriter& w;
  void operator()(const RunStart& m) { w.Put(m.t_s); w.Put<int32_t>(m.run); w.Put<uint8_t>(m.stereo_enabled); }
  void operator()(const GpsFix& m) {
    w.Put(m.t_s); w.Put<uint8_t>(m.valid); w.Put(m.latitude_deg); w.Put(m.longitude_deg);
    w.Put(m.east_m); w.Put(m.north_m); w.Put(m.sigma_m);
  }
  void operator()(const ImuSample& m) {
    w.Put(m.t_s); PutVec3(w, m.accel_mps2); PutVec3(w, m.gyro_radps);
    w.Put(m.roll_rad); w.Put(m.pitch_rad); w.Put(m.yaw_rad);
  }
  void operator()(const WheelEncoders& m) {
    w.Put(m.t_s); w.Put(m.left_ticks); w.Put(m.right_ticks); w.Put<int32_t>(m.ticks_per_rev); w.Put(m.wheel_radius_m);
  }
  void operator()(const IrRanges& m) {
    w.Put(m.t_s); w.Put(m.left_range_m); w.Put(m.right_range_m); w.Put(m.max_range_m);
  }
  void operator()(const BumperState& m) { w.Put(m.t_s); w.Put<uint8_t>(m.pressed); }
  void operator()(const MotorState& m) {
    w.Put(m.t_s); w.Put(m.left_current_a); w.Put(m.right_current_a); w.Put(m.slip);
  }
  void operator()(const CameraTick& m) {
    w.Put(m.t_s);
    w.Put<uint32_t>(static_cast<uint32_t>(m.frames.size()));
    for (const StereoFrame& f : m.frames) PutFrame(w, f);
  }
  void operator()(const ControlTick& m) { w.Put(m.t_s); }
  void operator()(const RunEnd& m) { w.Put(m.t_s); w.Put<int32_t>(m.run); }
  void operator()(const WheelCommand& m) { w.Put(m.t_s); w.Put(m.left_mps); w.Put(m.right_mps); }
  void operator()(const PoseEstimate& m) {
    w.Put(m.t_s); PutPose(w, m.X_WV); w.Put(m.yaw_rad); w.Put(m.speed_mps); w.Put(m.yaw_rate_radps);
    for (int i = 0; i < 9; ++i) w.Put(m.covariance_xy_yaw.data()[i]);
  }
};

template <typename T>
T Decode(ByteReader& r);
template <>
RunStart Decode(ByteReader& r) {
  RunStart m; m.t_s = r.Get<double>(); m.run = r.Get<int32_t>(); m.stereo_enabled = r.Get<uint8_t>() != 0;
  return m;
}
template <>
GpsFix Decode(ByteReader& r) {
  GpsFix m; m.t_s = r.Get<double>(); m.valid = r.Get<uint8_t>() != 0; m.latitude_deg = r.Get<double>();
  m.longitude_deg = r.Get<double>(); m.east_m = r.Get<double>(); m.north_m = r.Get<double>(); m.sigma_m = r.Get<double>();
  return m;
}
template <>
ImuSample Decode(ByteReader& r) {
  ImuSample m; m.t_s = r.Get<double>(); m.accel_mps2 = GetVec3(r); m.gyro_radps = GetVec3(r);
  m.roll_rad = r.Get<double>(); m.pitch_rad = r.Get<double>(); m.yaw_rad = r.Get<double>();
  return m;
}
template <>
WheelEncoders Decode(ByteReader& r) {
  WheelEncoders m; m.t_s = r.Get<double>(); m.left_ticks = r.Get<int64_t>(); m.right_ticks = r.Get<int64_t>();
  m.ticks_per_rev = r.Get<int32_t>(); m.wheel_radius_m = r.Get<double>();
  return m;
}
template <>
IrRanges Decode(ByteReader& r) {
  IrRanges m; m.t_s = r.Get<double>(); m.left_range_m = r.Get<double>(); m.right_range_m = r.Get<double>();
  m.max_range_m = r.Get<double>();
  return m;
}
template <>
BumperState Decode(ByteReader& r) {
  BumperState m; m.t_s = r.Get<double>(); m.pressed = r.Get<uint8_t>() != 0;
  return m;
}
template <>
MotorState Decode(ByteReader& r) {
  MotorState m; m.t_s = r.Get<double>(); m.left_current_a = r.Get<double>(); m.right_current_a = r.Get<double>();
  m.slip = r.Get<double>();
  return m;
}
template <>
CameraTick Decode(ByteReader& r) {
  CameraTick m;
  m.t_s = r.Get<double>();
  const uint32_t n = r.Get<uint32_t>();
  if (n > kMaxFramesPerTick) throw std::out_of_range(fmt::format("{} frames in one camera tick", n));
  for (uint32_t i = 0; i < n; ++i) m.frames.push_back(GetFrame(r));
  return m;
}
template <>
ControlTick Decode(ByteReader& r) { return ControlTick{r.Get<double>()}; }
template <>
RunEnd Decode(ByteReader& r) {
  RunEnd m; m.t_s = r.Get<double>(); m.run = r.Get<int32_t>();
  return m;
}
template <>
WheelCommand Decode(ByteReader& r) {
  WheelCommand m; m.t_s = r.Get<double>(); m.left_mps = r.Get<double>(); m.right_mps = r.Get<double>();
  return m;
}
template <>
PoseEstimate Decode(ByteReader& r) {
  PoseEstimate m; m.t_s = r.Get<double>(); m.X_WV = GetPose(r); m.yaw_rad = r.Get<double>();
  m.speed_mps = r.Get<double>(); m.yaw_rate_radps = r.Get<double>();
  for (int i = 0; i < 9; ++i) m.covariance_xy_yaw.data()[i] = r.Get<double>();
  return m;
}

// Decodes a message of the type named `type` into whichever variant holds that type.
template <typename Variant, std::size_t I = 0>
bool DecodeInto(const std::string& type, ByteReader& r, std::variant<RobotInput, RobotOutput>& out) {
  if constexpr (I == std::variant_size_v<Variant>) {
    return false;
  } else {
    using T = std::variant_alternative_t<I, Variant>;
    if (type == LogType<T>::kName) {
      out = Variant(Decode<T>(r));
      return true;
    }
    return DecodeInto<Variant, I + 1>(type, r, out);
  }
}

template <typename Variant>
std::string TopicOfVariant(const Variant& m) {
  return std::visit([](const auto& x) { return std::string(LogType<std::decay_t<decltype(x)>>::kTopic); }, m);
}
template <typename Variant>
std::string TypeOfVariant(const Variant& m) {
  return std::visit([](const auto& x) { return std::string(LogType<std::decay_t<decltype(x)>>::kName); }, m);
}

std::string HexFloats(std::span<const double> values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) s += fmt::format("{}{:a}", i == 0 ? "" : ",", values[i]);
  return s;
}

// The pose's upper 3x4, row by row.
std::vector<double> PoseNumbers(const Eigen::Isometry3d& X) {
  std::vector<double> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m.push_back(X.matrix()(r, c));
  return m;
}

}  // namespace

std::string TopicOf(const RobotInput& message) { return TopicOfVariant(message); }
std::string TopicOf(const RobotOutput& message) { return TopicOfVariant(message); }

// ---- writer -----------------------------------------------------------------

RobotLogWriter::RobotLogWriter(const std::string& path) : path_(path), partial_path_(path + ".partial") {
  namespace fs = std::filesystem;
  if (fs::path(path).has_parent_path()) CreateOutputDirectory(fs::path(path).parent_path().string());
  // A killed course's leftovers: a stale WAL must not be replayed into the new file.
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((partial_path_ + suffix).c_str());
  const int rc = sqlite3_open(partial_path_.c_str(), &db_);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw IoError(fmt::format("{}: cannot create log: {}", partial_path_, msg));
  }
  try {
    // Write-ahead log with a commit at every camera tick and run end (Insert):
    // a killed process leaves a partial file whose committed prefix reads back.
    // synchronous=OFF: a commit survives the process dying (the OS holds the
    // pages), not a power cut, and costs no fsync.
    Sqlite::Exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=OFF;", partial_path_);
    Sqlite::Exec(db_, kSchema, partial_path_);
    Sqlite::Exec(db_, "BEGIN", partial_path_);
    Sqlite::Check(db_, sqlite3_prepare_v2(db_, "INSERT INTO messages(topic_id, run, timestamp, data) VALUES(?,?,?,?)",
                                          -1, &insert_, nullptr),
                  partial_path_, "prepare");
    SetMetadata("format", "lagr-robot-log");
    SetMetadata("format_version", std::to_string(kRobotLogFormatVersion));
    SetMetadata("serialization_format", kSerializationFormat);
  } catch (...) {
    // No destructor runs for a constructor that throws: let the handle go here.
    sqlite3_finalize(insert_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

RobotLogWriter::~RobotLogWriter() {
  try {
    Close();
  } catch (...) {
    // A destructor must not throw; an explicit Close() reports errors.
  }
}

void RobotLogWriter::SetMetadata(const std::string& key, const std::string& value) {
  if (db_ == nullptr) throw std::logic_error("RobotLogWriter::SetMetadata after Close");
  sqlite3_stmt* st = nullptr;
  Sqlite::Check(db_, sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO metadata(key, value) VALUES(?,?)", -1, &st, nullptr),
                partial_path_, "prepare");
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  Sqlite::Check(db_, rc, partial_path_, "metadata");
}

void RobotLogWriter::SetMetadataNumbers(const std::string& key, std::span<const double> values) {
  SetMetadata(key, HexFloats(values));
}

void RobotLogWriter::SetCourseTask(const CourseTask& task) {
  const std::vector<double> start = PoseNumbers(task.X_WV_start);
  SetMetadataNumbers("task.start_pose", start);
  SetMetadataNumbers("task.goal_W_m", std::vector<double>{task.goal_W_m.x(), task.goal_W_m.y()});
  SetMetadataNumbers("task.goal_tolerance_m", std::vector<double>{task.goal_tolerance_m});
  SetMetadataNumbers("task.time_limit_s", std::vector<double>{task.time_limit_s});
  SetMetadata("task.seed", std::to_string(task.seed));
  SetMetadataNumbers("task.area_min_W_m", std::vector<double>{task.area_min_W_m.x(), task.area_min_W_m.y()});
  SetMetadataNumbers("task.area_max_W_m", std::vector<double>{task.area_max_W_m.x(), task.area_max_W_m.y()});
  SetMetadataNumbers("task.geofence_m", std::vector<double>{task.geofence_m});
}

int RobotLogWriter::TopicId(const std::string& topic, const std::string& type) {
  for (const auto& [name, id] : topics_) {
    if (name == topic) return id;
  }
  const int id = static_cast<int>(topics_.size()) + 1;
  sqlite3_stmt* st = nullptr;
  Sqlite::Check(db_, sqlite3_prepare_v2(db_, "INSERT INTO topics(id, name, type, serialization_format) VALUES(?,?,?,?)",
                                        -1, &st, nullptr),
                partial_path_, "prepare");
  sqlite3_bind_int(st, 1, id);
  sqlite3_bind_text(st, 2, topic.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 3, type.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 4, kSerializationFormat, -1, SQLITE_STATIC);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  Sqlite::Check(db_, rc, partial_path_, "topic");
  topics_.emplace_back(topic, id);
  return id;
}

void RobotLogWriter::Insert(int run, const std::string& topic, const std::string& type, double t_s,
                            const std::vector<uint8_t>& data) {
  if (db_ == nullptr) throw std::logic_error("RobotLogWriter::Write after Close");
  sqlite3_reset(insert_);
  sqlite3_bind_int(insert_, 1, TopicId(topic, type));
  sqlite3_bind_int(insert_, 2, run);
  sqlite3_bind_int64(insert_, 3, std::llround(t_s * 1e9));
  sqlite3_bind_blob64(insert_, 4, data.data(), data.size(), SQLITE_TRANSIENT);
  Sqlite::Check(db_, sqlite3_step(insert_), partial_path_, "insert");
  ++message_count_;
}

void RobotLogWriter::Write(int run, const RobotInput& message) {
  ByteWriter w;
  std::visit(Encoder{w}, message);
  Insert(run, TopicOfVariant(message), TypeOfVariant(message), TimeOf(message), w.bytes());
  if (std::holds_alternative<CameraTick>(message) || std::holds_alternative<RunEnd>(message)) Commit();
}

void RobotLogWriter::Commit() {
  if (db_ == nullptr) throw std::logic_error("RobotLogWriter::Commit after Close");
  Sqlite::Exec(db_, "COMMIT; BEGIN", partial_path_);
}

void RobotLogWriter::Write(int run, const RobotOutput& message) {
  ByteWriter w;
  std::visit(Encoder{w}, message);
  Insert(run, TopicOfVariant(message), TypeOfVariant(message), TimeOf(message), w.bytes());
}

void RobotLogWriter::Close() {
  if (db_ == nullptr) return;
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  // Back to a rollback journal: the checkpoint folds the WAL into the file and
  // removes it, so the finished log is one self-contained file.
  Sqlite::Exec(db_, "COMMIT; PRAGMA journal_mode=DELETE;", partial_path_);
  sqlite3_close(db_);
  db_ = nullptr;
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    throw IoError(fmt::format("{}: cannot rename the finished log into place: {}", path_, std::strerror(errno)));
  }
}

// ---- reader -----------------------------------------------------------------

RobotLogReader::RobotLogReader(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ConfigError(fmt::format("{}: no such log file", path));
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError(fmt::format("{}: not a file", path));
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    db_ = nullptr;
    throw ConfigError(fmt::format("{}: cannot open log: {}", path, msg));
  }
  const auto format = metadata("format");
  if (!format || *format != "lagr-robot-log") {
    sqlite3_close(db_);
    db_ = nullptr;
    throw ConfigError(fmt::format("{}: not a lagr robot log", path));
  }
  const auto version = metadata("format_version");
  if (!version || *version != std::to_string(kRobotLogFormatVersion)) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw ConfigError(fmt::format("{}: log format version {} is not supported (this lagr reads version {})", path,
                                  version.value_or("?"), kRobotLogFormatVersion));
  }
  const int rc = sqlite3_prepare_v2(
      db_,
      "SELECT m.run, t.name, t.type, m.data FROM messages m JOIN topics t ON t.id = m.topic_id "
      "ORDER BY m.id",
      -1, &select_, nullptr);
  if (rc != SQLITE_OK) {
    std::string msg = sqlite3_errmsg(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw ConfigError(fmt::format("{}: corrupt log: {}", path, msg));
  }
}

RobotLogReader::~RobotLogReader() {
  sqlite3_finalize(select_);
  sqlite3_close(db_);
}

std::optional<std::string> RobotLogReader::metadata(const std::string& key) const {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT value FROM metadata WHERE key = ?", -1, &st, nullptr) != SQLITE_OK) {
    sqlite3_finalize(st);
    return std::nullopt;
  }
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  std::optional<std::string> out;
  if (sqlite3_step(st) == SQLITE_ROW) {
    const unsigned char* text = sqlite3_column_text(st, 0);
    out = text ? reinterpret_cast<const char*>(text) : "";
  }
  sqlite3_finalize(st);
  return out;
}

std::string RobotLogReader::RequireMetadata(const std::string& key) const {
  auto v = metadata(key);
  if (!v) throw ConfigError(fmt::format("{}: log metadata has no '{}'", path_, key));
  return *v;
}

namespace {

// Log metadata is text: a corrupt or hand-edited log must fail with the file,
// the key and the value, never with std::stoi's bare "stoi". One parser for
// every number (one value, or one item of a comma list).
template <typename T>
T ParseMetadataNumber(const std::string& path, const std::string& key, const std::string& value, std::string_view item) {
  const std::string where = item == std::string_view(value)
                                ? fmt::format("{}: metadata {} ('{}')", path, key, value)
                                : fmt::format("{}: metadata {} ('{}'): '{}'", path, key, value, item);
  T x{};
  if constexpr (std::is_floating_point_v<T>) {
    // strtod, not from_chars: the writer stores doubles as hex floats ("0x1.8p+0").
    const std::string text(item);
    char* end = nullptr;
    x = std::strtod(text.c_str(), &end);
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || end != text.c_str() + text.size()) {
      throw ConfigError(fmt::format("{} is not a number", where));
    }
    if (!std::isfinite(x)) throw ConfigError(fmt::format("{} is not a finite number", where));
  } else {
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), x);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
      throw ConfigError(fmt::format("{} is not a whole number in [{}, {}]", where, std::numeric_limits<T>::min(),
                                    std::numeric_limits<T>::max()));
    }
  }
  return x;
}

}  // namespace

double RobotLogReader::MetadataDouble(const std::string& key) const {
  const std::string v = RequireMetadata(key);
  return ParseMetadataNumber<double>(path_, key, v, v);
}

uint64_t RobotLogReader::MetadataUint64(const std::string& key) const {
  const std::string v = RequireMetadata(key);
  return ParseMetadataNumber<uint64_t>(path_, key, v, v);
}

std::vector<double> RobotLogReader::MetadataDoubles(const std::string& key, std::size_t count) const {
  const std::string value = RequireMetadata(key);
  std::vector<double> list;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = value.find(',', pos);
    const std::string_view item =
        std::string_view(value).substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    list.push_back(ParseMetadataNumber<double>(path_, key, value, item));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (list.size() != count) {
    throw ConfigError(fmt::format("{}: metadata {} ('{}') has {} numbers, expected {}", path_, key, value, list.size(), count));
  }
  return list;
}

std::string RobotLogReader::MetadataChoice(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string value = RequireMetadata(key);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    throw ConfigError(fmt::format("{}: metadata {} ('{}') is not one of {}", path_, key, value, fmt::join(allowed, ", ")));
  }
  return value;
}

CourseTask RobotLogReader::ReadCourseTask() const {
  CourseTask task;
  const std::vector<double> m = MetadataDoubles("task.start_pose", 12);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) task.X_WV_start.matrix()(r, c) = m[static_cast<std::size_t>(r * 4 + c)];
  const std::vector<double> goal = MetadataDoubles("task.goal_W_m", 2);
  task.goal_W_m = {goal[0], goal[1]};
  task.goal_tolerance_m = MetadataDouble("task.goal_tolerance_m");
  task.time_limit_s = MetadataDouble("task.time_limit_s");
  task.seed = MetadataUint64("task.seed");
  const std::vector<double> lo = MetadataDoubles("task.area_min_W_m", 2), hi = MetadataDoubles("task.area_max_W_m", 2);
  task.area_min_W_m = {lo[0], lo[1]};
  task.area_max_W_m = {hi[0], hi[1]};
  task.geofence_m = MetadataDouble("task.geofence_m");
  if (!(task.goal_tolerance_m > 0) || !(task.time_limit_s > 0) || !(task.geofence_m >= 0) ||
      !(task.area_min_W_m.array() < task.area_max_W_m.array()).all()) {
    throw ConfigError(fmt::format("{}: metadata task.*: the course task is not valid (tolerance {}, time limit {}, "
                                  "geofence {}, area [{}, {}] to [{}, {}])",
                                  path_, task.goal_tolerance_m, task.time_limit_s, task.geofence_m, lo[0], lo[1],
                                  hi[0], hi[1]));
  }
  return task;
}

std::optional<LogMessage> RobotLogReader::Next() {
  const int rc = sqlite3_step(select_);
  if (rc == SQLITE_DONE) return std::nullopt;
  if (rc != SQLITE_ROW) throw ConfigError(fmt::format("{}: corrupt log: {}", path_, sqlite3_errmsg(db_)));
  LogMessage msg;
  msg.run = sqlite3_column_int(select_, 0);
  const unsigned char* topic = sqlite3_column_text(select_, 1);
  const unsigned char* type_text = sqlite3_column_text(select_, 2);
  msg.topic = topic ? reinterpret_cast<const char*>(topic) : "";
  const std::string type = type_text ? reinterpret_cast<const char*>(type_text) : "";
  const auto* blob = static_cast<const uint8_t*>(sqlite3_column_blob(select_, 3));
  const int size = sqlite3_column_bytes(select_, 3);
  ByteReader r({blob, static_cast<std::size_t>(size)});
  try {
    if (!DecodeInto<RobotInput>(type, r, msg.payload) && !DecodeInto<RobotOutput>(type, r, msg.payload)) {
      throw std::out_of_range(fmt::format("unknown message type '{}'", type));
    }
  } catch (const std::out_of_range& e) {
    throw ConfigError(fmt::format("{}: corrupt message on {} (run {}): {}", path_, msg.topic, msg.run, e.what()));
  }
  if (!r.at_end()) throw ConfigError(fmt::format("{}: corrupt message on {}: trailing bytes", path_, msg.topic));
  msg.t_s = std::visit([](const auto& v) { return TimeOf(v); }, msg.payload);
  return msg;
}

}  // namespace lagr::tools
