// FaultSchedule: the `faults:` section of a world file (or of a file holding
// only that section, `lagr course --faults FILE`): sensor faults the simulated
// robot suffers, each in its sensor's output and nowhere else (docs/faults.md).
//
// Each entry is one kind of fault, scheduled one of three ways:
//   - at_s: once, from at_s for duration_s of run time;
//   - rate_per_min: at random, starts a Poisson process of that rate, each
//     lasting duration_s;
//   - probability: at random, each camera tick independently (camera kinds).
// Random faults draw from a stream of their own, from the course seed, the run,
// the kind and the entry's place among the entries of its kind
// (vehicle/model/sensor_faults.h), so adding one fault never moves another's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/common/settings.h"

namespace lagr::vehicle {

enum class FaultKind {
  kGpsOutage,       // fixes invalid (no solution)
  kGpsJump,         // fixes offset by (offset_east_m, offset_north_m): multipath
  kGyroBias,        // the INS gyro's yaw-axis rate reads gyro_bias_radps more
  kEncoderDropout,  // no wheel-encoder readings
  kCameraDrop,      // a camera tick is lost: no frames of any pair
  kCameraLate,      // a camera tick arrives delay_s late, with its capture time stamp
  kPairLost,        // stereo pair `pair` delivers no frames
  kBumperStuck,     // the bumper reads pressed
};

// The names used in files and results ("gps_outage", ...), in FaultKind order.
const std::vector<std::string>& FaultKindNames();
const std::string& ToString(FaultKind kind);
// Kinds that apply per camera tick and so may be given a probability.
bool IsPerTick(FaultKind kind);

struct FaultSpec {
  FaultKind kind = FaultKind::kGpsOutage;
  int run = 0;                           // 0: every run; k: run k only
  std::optional<double> at_s;            // run time of the start
  std::optional<double> rate_per_min;    // random starts per minute of run time
  std::optional<double> probability;     // per camera tick
  double duration_s = 10.0;              // with at_s or rate_per_min
  double offset_east_m = 5.0;            // gps_jump
  double offset_north_m = 0.0;           // gps_jump
  double gyro_bias_radps = 0.02;         // gyro_bias, about the vehicle's z axis
  double delay_s = 0.5;                  // camera_late
  int pair = 0;                          // pair_lost: which pair (0 = left pair)

  static const Settings<FaultSpec>& Declaration();
};

struct FaultSchedule {
  std::vector<FaultSpec> faults;

  bool empty() const { return faults.empty(); }
  static const Settings<FaultSchedule>& Declaration();
  // The `faults` key of a file's root mapping (absent: no faults).
  static FaultSchedule FromYaml(YamlMap& root);
  // A file holding only `faults:`; an unknown top-level key is an error.
  static FaultSchedule LoadFile(const std::string& path);
  // The `faults:` of a world file (the world loader leaves the section to this).
  static FaultSchedule LoadFromWorldFile(const std::string& path);
};

// The file `lagr course --faults` reads: one section, faults.
const SettingsFile& FaultFile();

// The most entries a schedule may hold.
inline constexpr int kMaxFaults = 64;

}  // namespace lagr::vehicle
