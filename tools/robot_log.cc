#include "tools/robot_log.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sqlite3.h>

#include "vehicle/interface/byte_codec.h"
#include "vehicle/interface/config_error.h"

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

constexpr const char* kSerializationFormat = "lagr-binary-1";

struct Sqlite {
  static void Check(sqlite3* db, int rc, const std::string& path, const char* what) {
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) {
      throw ConfigError(fmt::format("{}: {}: {}", path, what, db ? sqlite3_errmsg(db) : sqlite3_errstr(rc)));
    }
  }
  static void Exec(sqlite3* db, const std::string& sql, const std::string& path) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      throw ConfigError(fmt::format("{}: {}", path, msg));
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
ImageRgb8 GetImage(ByteReader& r) {
  ImageRgb8 img;
  img.width = r.Get<int32_t>();
  img.height = r.Get<int32_t>();
  if (img.width == 0 || img.height == 0) return img;
  const std::vector<uint8_t> png = r.GetBytes();
  cv::Mat bgr = cv::imdecode(png, cv::IMREAD_COLOR);
  if (bgr.empty() || bgr.cols != img.width || bgr.rows != img.height) throw std::out_of_range("corrupt image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  img.data.assign(rgb.data, rgb.data + rgb.total() * 3);
  return img;
}

struct Encoder {
  ByteWriter& w;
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
  void operator()(const StereoFrame& m) {
    w.Put(m.t_s); w.Put<int32_t>(m.pair_index);
    const PinholeIntrinsics& k = m.model.intrinsics;
    w.Put<int32_t>(k.width); w.Put<int32_t>(k.height);
    w.Put(k.fx_px); w.Put(k.fy_px); w.Put(k.cx_px); w.Put(k.cy_px);
    w.Put(m.model.baseline_m); PutPose(w, m.model.X_VC);
    PutImage(w, m.left); PutImage(w, m.right);
    w.Put<int32_t>(m.ideal_depth_m.width); w.Put<int32_t>(m.ideal_depth_m.height);
    w.PutVector(m.ideal_depth_m.data);
  }
  void operator()(const WheelCommand& m) { w.Put(m.t_s); w.Put(m.left_mps); w.Put(m.right_mps); }
  void operator()(const PoseEstimate& m) {
    w.Put(m.t_s); PutPose(w, m.X_WV); w.Put(m.yaw_rad); w.Put(m.speed_mps); w.Put(m.yaw_rate_radps);
    for (int i = 0; i < 9; ++i) w.Put(m.covariance_xy_yaw.data()[i]);
  }
};

LogPayload Decode(const std::string& type, ByteReader& r) {
  if (type == "GpsFix") {
    GpsFix m; m.t_s = r.Get<double>(); m.valid = r.Get<uint8_t>() != 0; m.latitude_deg = r.Get<double>();
    m.longitude_deg = r.Get<double>(); m.east_m = r.Get<double>(); m.north_m = r.Get<double>(); m.sigma_m = r.Get<double>();
    return m;
  }
  if (type == "ImuSample") {
    ImuSample m; m.t_s = r.Get<double>(); m.accel_mps2 = GetVec3(r); m.gyro_radps = GetVec3(r);
    m.roll_rad = r.Get<double>(); m.pitch_rad = r.Get<double>(); m.yaw_rad = r.Get<double>();
    return m;
  }
  if (type == "WheelEncoders") {
    WheelEncoders m; m.t_s = r.Get<double>(); m.left_ticks = r.Get<int64_t>(); m.right_ticks = r.Get<int64_t>();
    m.ticks_per_rev = r.Get<int32_t>(); m.wheel_radius_m = r.Get<double>();
    return m;
  }
  if (type == "IrRanges") {
    IrRanges m; m.t_s = r.Get<double>(); m.left_range_m = r.Get<double>(); m.right_range_m = r.Get<double>();
    m.max_range_m = r.Get<double>();
    return m;
  }
  if (type == "BumperState") {
    BumperState m; m.t_s = r.Get<double>(); m.pressed = r.Get<uint8_t>() != 0;
    return m;
  }
  if (type == "MotorState") {
    MotorState m; m.t_s = r.Get<double>(); m.left_current_a = r.Get<double>(); m.right_current_a = r.Get<double>();
    m.slip = r.Get<double>();
    return m;
  }
  if (type == "StereoFrame") {
    StereoFrame m; m.t_s = r.Get<double>(); m.pair_index = r.Get<int32_t>();
    PinholeIntrinsics& k = m.model.intrinsics;
    k.width = r.Get<int32_t>(); k.height = r.Get<int32_t>();
    k.fx_px = r.Get<double>(); k.fy_px = r.Get<double>(); k.cx_px = r.Get<double>(); k.cy_px = r.Get<double>();
    m.model.baseline_m = r.Get<double>(); m.model.X_VC = GetPose(r);
    m.left = GetImage(r); m.right = GetImage(r);
    m.ideal_depth_m.width = r.Get<int32_t>(); m.ideal_depth_m.height = r.Get<int32_t>();
    m.ideal_depth_m.data = r.GetVector<float>();
    return m;
  }
  if (type == "WheelCommand") {
    WheelCommand m; m.t_s = r.Get<double>(); m.left_mps = r.Get<double>(); m.right_mps = r.Get<double>();
    return m;
  }
  if (type == "PoseEstimate") {
    PoseEstimate m; m.t_s = r.Get<double>(); m.X_WV = GetPose(r); m.yaw_rad = r.Get<double>();
    m.speed_mps = r.Get<double>(); m.yaw_rate_radps = r.Get<double>();
    for (int i = 0; i < 9; ++i) m.covariance_xy_yaw.data()[i] = r.Get<double>();
    return m;
  }
  throw std::out_of_range("unknown message type '" + type + "'");
}

double TimeOf(const LogPayload& p) {
  return std::visit([](const auto& m) { return m.t_s; }, p);
}

}  // namespace

std::string TypeNameOf(const LogPayload& payload) {
  static const char* kNames[] = {"GpsFix",     "ImuSample",   "WheelEncoders", "IrRanges",    "BumperState",
                                 "MotorState", "StereoFrame", "WheelCommand",  "PoseEstimate"};
  return kNames[payload.index()];
}

std::string TopicOf(const LogPayload& payload) {
  static const char* kTopics[] = {"/gps",   "/imu",   "/encoders",    "/ir",          "/bumper",
                                  "/motor", "/stereo", "/cmd_wheels", "/pose_estimate"};
  if (const auto* f = std::get_if<StereoFrame>(&payload)) return fmt::format("/stereo/{}", f->pair_index);
  return kTopics[payload.index()];
}

// ---- writer -----------------------------------------------------------------

RobotLogWriter::RobotLogWriter(const std::string& path) : path_(path), partial_path_(path + ".partial") {
  namespace fs = std::filesystem;
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  std::remove(partial_path_.c_str());
  Sqlite::Check(nullptr, sqlite3_open(partial_path_.c_str(), &db_), partial_path_, "cannot create log");
  // The partial file is renamed only when complete, so durability pragmas buy nothing here.
  Sqlite::Exec(db_, "PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF;", partial_path_);
  Sqlite::Exec(db_, kSchema, partial_path_);
  Sqlite::Exec(db_, "BEGIN", partial_path_);
  Sqlite::Check(db_, sqlite3_prepare_v2(db_, "INSERT INTO messages(topic_id, run, timestamp, data) VALUES(?,?,?,?)",
                                        -1, &insert_, nullptr),
                partial_path_, "prepare");
  SetMetadata("format", "lagr-robot-log");
  SetMetadata("format_version", std::to_string(kRobotLogFormatVersion));
  SetMetadata("serialization_format", kSerializationFormat);
}

RobotLogWriter::~RobotLogWriter() {
  try {
    Close();
  } catch (...) {
    // A destructor must not throw; an explicit Close() reports errors.
  }
}

void RobotLogWriter::SetMetadata(const std::string& key, const std::string& value) {
  sqlite3_stmt* st = nullptr;
  Sqlite::Check(db_, sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO metadata(key, value) VALUES(?,?)", -1, &st, nullptr),
                partial_path_, "prepare");
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  Sqlite::Check(db_, rc, partial_path_, "metadata");
}

int RobotLogWriter::TopicId(const LogPayload& payload) {
  const std::string topic = TopicOf(payload);
  for (const auto& [name, id] : topics_) {
    if (name == topic) return id;
  }
  const int id = static_cast<int>(topics_.size()) + 1;
  sqlite3_stmt* st = nullptr;
  Sqlite::Check(db_, sqlite3_prepare_v2(db_, "INSERT INTO topics(id, name, type, serialization_format) VALUES(?,?,?,?)",
                                        -1, &st, nullptr),
                partial_path_, "prepare");
  const std::string type = TypeNameOf(payload);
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

void RobotLogWriter::Write(int run, const LogPayload& payload) {
  if (db_ == nullptr) throw std::logic_error("RobotLogWriter::Write after Close");
  ByteWriter w;
  std::visit(Encoder{w}, payload);
  sqlite3_reset(insert_);
  sqlite3_bind_int(insert_, 1, TopicId(payload));
  sqlite3_bind_int(insert_, 2, run);
  sqlite3_bind_int64(insert_, 3, std::llround(TimeOf(payload) * 1e9));
  sqlite3_bind_blob64(insert_, 4, w.bytes().data(), w.bytes().size(), SQLITE_TRANSIENT);
  Sqlite::Check(db_, sqlite3_step(insert_), partial_path_, "insert");
  ++message_count_;
}

void RobotLogWriter::Close() {
  if (db_ == nullptr) return;
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  Sqlite::Exec(db_, "COMMIT", partial_path_);
  sqlite3_close(db_);
  db_ = nullptr;
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    throw ConfigError(fmt::format("{}: cannot rename the finished log into place", path_));
  }
}

// ---- reader -----------------------------------------------------------------

RobotLogReader::RobotLogReader(const std::string& path) : path_(path) {
  if (!std::filesystem::exists(path)) throw ConfigError(fmt::format("{}: no such log file", path));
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
  if (sqlite3_step(st) == SQLITE_ROW) out = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
  return out;
}

std::optional<LogMessage> RobotLogReader::Next() {
  const int rc = sqlite3_step(select_);
  if (rc == SQLITE_DONE) return std::nullopt;
  if (rc != SQLITE_ROW) throw ConfigError(fmt::format("{}: corrupt log: {}", path_, sqlite3_errmsg(db_)));
  LogMessage msg;
  msg.run = sqlite3_column_int(select_, 0);
  msg.topic = reinterpret_cast<const char*>(sqlite3_column_text(select_, 1));
  const std::string type = reinterpret_cast<const char*>(sqlite3_column_text(select_, 2));
  const auto* blob = static_cast<const uint8_t*>(sqlite3_column_blob(select_, 3));
  const int size = sqlite3_column_bytes(select_, 3);
  ByteReader r({blob, static_cast<std::size_t>(size)});
  try {
    msg.payload = Decode(type, r);
  } catch (const std::out_of_range& e) {
    throw ConfigError(fmt::format("{}: corrupt message on {} (run {}): {}", path_, msg.topic, msg.run, e.what()));
  }
  if (!r.at_end()) throw ConfigError(fmt::format("{}: corrupt message on {}: trailing bytes", path_, msg.topic));
  msg.t_s = TimeOf(msg.payload);
  return msg;
}

}  // namespace lagr::tools
