#include "vehicle/model/fault_schedule.h"

#include <stdexcept>

namespace lagr::vehicle {

const std::vector<std::string>& FaultKindNames() {
  static const std::vector<std::string> names = {"gps_outage",  "gps_jump",  "gyro_bias", "encoder_dropout",
                                                 "camera_drop", "camera_late", "pair_lost", "bumper_stuck"};
  return names;
}

const std::string& ToString(FaultKind kind) { return FaultKindNames().at(static_cast<std::size_t>(kind)); }

bool IsPerTick(FaultKind kind) { return kind == FaultKind::kCameraDrop || kind == FaultKind::kCameraLate; }

const Settings<FaultSpec>& FaultSpec::Declaration() {
  static const Settings<FaultSpec> s = [] {
    Settings<FaultSpec> s("faults", "one sensor fault: its kind, when (one of at_s, rate_per_min, probability) and how");
    std::vector<std::pair<std::string, FaultKind>> kinds;
    for (std::size_t k = 0; k < FaultKindNames().size(); ++k)
      kinds.emplace_back(FaultKindNames()[k], static_cast<FaultKind>(k));
    s.Choice("kind", &FaultSpec::kind, kinds, "what fails (docs/faults.md: what each does to its sensor)").Required();
    s.Field("run", &FaultSpec::run, Range::Closed(0, 100), "", "the run it strikes; 0 = every run");
    s.Field("at_s", &FaultSpec::at_s, Range::Closed(0, 1e5), "s", "start, in run time", "absent: random");
    s.Field("rate_per_min", &FaultSpec::rate_per_min, Range::LeftOpen(0, 60), "1/min",
            "random starts per minute (Poisson), each lasting duration_s", "absent");
    s.Field("probability", &FaultSpec::probability, Range::Closed(0, 1), "",
            "camera_drop, camera_late: chance for each camera tick", "absent");
    s.Field("duration_s", &FaultSpec::duration_s, Range::LeftOpen(0, 1e5), "s", "how long it lasts (at_s, rate_per_min)");
    s.Field("offset_east_m", &FaultSpec::offset_east_m, Range::Closed(-1000, 1000), "m", "gps_jump: east offset");
    s.Field("offset_north_m", &FaultSpec::offset_north_m, Range::Closed(-1000, 1000), "m", "gps_jump: north offset");
    s.Field("gyro_bias_radps", &FaultSpec::gyro_bias_radps, Range::Closed(-1, 1), "rad/s",
            "gyro_bias: added to the yaw-axis rate");
    s.Field("delay_s", &FaultSpec::delay_s, Range::LeftOpen(0, 10), "s", "camera_late: delivery delay");
    s.Field("pair", &FaultSpec::pair, Range::Closed(0, 3), "", "pair_lost: the stereo pair (0 = left pair)");
    s.Rules([](const FaultSpec& f, const SettingsRules& r) {
      const int ways = (f.at_s ? 1 : 0) + (f.rate_per_min ? 1 : 0) + (f.probability ? 1 : 0);
      r.Require(ways == 1, "give exactly one of at_s, rate_per_min, probability");
      r.Require(!f.probability || IsPerTick(f.kind),
                "probability is for camera_drop and camera_late (per camera tick); use at_s or rate_per_min");
    });
    return s;
  }();
  return s;
}

const Settings<FaultSchedule>& FaultSchedule::Declaration() {
  static const Settings<FaultSchedule> s = [] {
    Settings<FaultSchedule> s("", "sensor faults");
    s.List(&FaultSchedule::faults, 0, kMaxFaults, "the faults, each its own entry");
    s.Part("faults");  // a world file's root holds other sections; its loader rejects unknown keys
    return s;
  }();
  return s;
}

FaultSchedule FaultSchedule::FromYaml(YamlMap& root) { return Declaration().FromParent(root); }

const SettingsFile& FaultFile() {
  static const SettingsFile file("fault file (a world file's faults:, or lagr course --faults FILE)",
                                 {{"faults", "sensor faults: vehicle/model/fault_schedule.h"}});
  return file;
}

FaultSchedule FaultSchedule::LoadFile(const std::string& path) {
  YamlMap root = FaultFile().Load(path);
  FaultSchedule s = FromYaml(root);
  root.Finish();
  return s;
}

FaultSchedule FaultSchedule::LoadFromWorldFile(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  return FromYaml(root);
}

}  // namespace lagr::vehicle
