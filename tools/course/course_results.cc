#include "tools/course/course_results.h"

#include <array>
#include <numbers>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"

namespace lagr::tools {

std::optional<double> CourseResults::RatioToRun1(int run) const {
  if (runs.empty() || static_cast<int>(runs.size()) < run || runs.front().time_s <= 0.0) return std::nullopt;
  return runs[run - 1].time_s / runs.front().time_s;
}

namespace {

nlohmann::json ToJson(const vehicle::FaultSpec& f) {
  nlohmann::json j = {{"kind", vehicle::ToString(f.kind)}, {"run", f.run}};
  if (f.at_s) j["at_s"] = *f.at_s;
  if (f.rate_per_min) j["rate_per_min"] = *f.rate_per_min;
  if (f.probability) j["probability"] = *f.probability;
  if (!f.probability) j["duration_s"] = f.duration_s;
  switch (f.kind) {
    case vehicle::FaultKind::kGpsJump:
      j["offset_east_m"] = f.offset_east_m;
      j["offset_north_m"] = f.offset_north_m;
      break;
    case vehicle::FaultKind::kGyroBias: j["gyro_bias_radps"] = f.gyro_bias_radps; break;
    case vehicle::FaultKind::kCameraLate: j["delay_s"] = f.delay_s; break;
    case vehicle::FaultKind::kPairLost: j["pair"] = f.pair; break;
    default: break;
  }
  return j;
}

nlohmann::json ToJson(const vehicle::InjectedFault& f) {
  nlohmann::json j = {{"kind", vehicle::ToString(f.kind)}, {"entry", f.entry}, {"start_s", f.start_s}, {"end_s", f.end_s}};
  if (vehicle::IsPerTick(f.kind)) j["ticks"] = f.ticks;
  return j;
}

nlohmann::json ToJson(const onboard::SensorHealth& h) {
  return {{"gps_fixes_used", h.pose.gps_fixes_used},
          {"gps_fixes_invalid", h.pose.gps_fixes_invalid},
          {"gps_fixes_rejected", h.pose.gps_fixes_rejected},
          {"gps_relocks", h.pose.gps_relocks},
          {"heading_resets", h.pose.heading_resets},
          {"max_gps_innovation_sigma", h.pose.max_gps_mahalanobis},
          {"coasting_s", h.pose.coasting_s},
          {"longest_coast_s", h.pose.longest_coast_s},
          {"encoder_gaps", h.pose.encoder_gaps},
          {"encoder_gap_s", h.pose.encoder_gap_s},
          {"camera_ticks", h.camera_ticks},
          {"camera_ticks_missing", h.camera_ticks_missing},
          {"camera_ticks_late", h.camera_ticks_late},
          {"max_tick_age_s", h.max_tick_age_s},
          {"pair_frames_missing", h.pair_frames_missing},
          {"bumper_stuck_detections", h.bumper_stuck_detections},
          {"bumper_ignored_s", h.bumper_ignored_s}};
}

}  // namespace

nlohmann::json ToJson(const sim::Lighting& l) {
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  return {{"sun_azimuth_deg", l.sun_azimuth_rad * kRadToDeg},
          {"sun_elevation_deg", l.sun_elevation_rad * kRadToDeg},
          {"sky_brightness", l.sky_brightness},
          {"overcast", l.overcast},
          {"sky_color", {l.sky_color_rgb.x(), l.sky_color_rgb.y(), l.sky_color_rgb.z()}},
          {"shadows", l.shadows}};
}

nlohmann::json ToJson(const CourseResults& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunResult& run : r.runs) {
    nlohmann::json injected = nlohmann::json::array();
    for (const vehicle::InjectedFault& f : run.faults_injected) injected.push_back(ToJson(f));
    runs.push_back({{"run", run.run},
                    {"reached_goal", run.reached_goal},
                    {"time_s", run.time_s},
                    {"path_length_m", run.path_length_m},
                    {"bumper_hits", run.bumper_hits},
                    {"stalls", run.stalls},
                    {"time_in_untraversable_s", run.time_in_untraversable_s},
                    {"tipped", run.tipped},
                    {"max_roll_deg", run.max_roll_deg},
                    {"max_pitch_deg", run.max_pitch_deg},
                    {"tip_detected", run.tip_detected},
                    {"plans", run.plans},
                    {"plan_failures", run.plan_failures},
                    {"models", run.models},
                    {"output_digest", run.output_digest},
                    {"final_to_goal_m", run.final_to_goal_m},
                    {"failure", run.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(run.failure)},
                    {"wall_s", run.wall_s},
                    {"realtime_factor", run.realtime_factor},
                    {"pose_error", {{"max_m", run.pose_error.max_m},
                                    {"rms_m", run.pose_error.rms_m},
                                    {"max_yaw_deg", run.pose_error.max_yaw_deg}}},
                    {"faults_injected", injected},
                    {"sensor_health", ToJson(run.sensor_health)},
                    {"lighting", ToJson(run.lighting)}});
  }
  auto ratio = [&](int k) -> nlohmann::json {
    auto v = r.RatioToRun1(k);
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json components = nlohmann::json::object();
  const std::array<bool, 5> on = r.components.Switches();
  for (std::size_t k = 0; k < onboard::ComponentNames().size(); ++k) components[onboard::ComponentNames()[k]] = on[k];
  nlohmann::json ratios = nlohmann::json::array();
  for (int k = 1; k <= static_cast<int>(r.runs.size()); ++k) ratios.push_back(ratio(k));
  nlohmann::json faults = nlohmann::json::array();
  for (const vehicle::FaultSpec& f : r.faults.faults) faults.push_back(ToJson(f));
  return {{"lagr_version", r.lagr_version},
          {"lagr_commit", r.lagr_commit},
          {"world", r.world},
          {"world_path", r.world_path},
          {"mode", r.mode},
          {"components", components},
          {"models_file", r.models_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.models_path)},
          {"start_models", r.start_models},
          {"models_digest", r.models_digest.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.models_digest)},
          {"seed", r.seed},
          {"no_stereo_runs", r.no_stereo_runs},
          {"straight_line_m", r.straight_line_m},
          {"time_limit_s", r.time_limit_s},
          {"output_digest", r.output_digest},
          {"faults_file", r.faults_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.faults_path)},
          {"faults", faults},
          {"camera_exposure", r.camera_exposure},
          {"runs", runs},
          {"ratio_run2_run1", ratio(2)},
          {"ratio_run3_run1", ratio(3)},
          {"ratios_to_run1", ratios}};
}

std::string ToCsv(const CourseResults& r) {
  std::string out =
      "run,reached_goal,time_s,path_length_m,bumper_hits,stalls,time_in_untraversable_s,plans,plan_failures,"
      "models,wall_s,realtime_factor,tipped,max_roll_deg,max_pitch_deg,tip_detected,output_digest\n";
  for (const RunResult& run : r.runs) {
    out += fmt::format("{},{},{:.3f},{:.3f},{},{},{:.3f},{},{},{},{:.3f},{:.2f},{},{:.1f},{:.1f},{},{}\n", run.run,
                       run.reached_goal ? 1 : 0, run.time_s, run.path_length_m, run.bumper_hits, run.stalls,
                       run.time_in_untraversable_s, run.plans, run.plan_failures, run.models, run.wall_s,
                       run.realtime_factor, run.tipped ? 1 : 0, run.max_roll_deg, run.max_pitch_deg,
                       run.tip_detected ? 1 : 0, run.output_digest);
  }
  return out;
}

void WriteCourseResults(const CourseResults& results, const std::string& dir) {
  WriteFileAtomically(dir + "/results.json", std::string_view(ToJson(results).dump(2) + "\n"));
  WriteFileAtomically(dir + "/results.csv", std::string_view(ToCsv(results)));
}

}  // namespace lagr::tools
