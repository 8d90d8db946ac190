#include "tools/course/course_results.h"

#include <array>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"

namespace lagr::tools {

std::optional<double> CourseResults::RatioToRun1(int run) const {
  if (runs.empty() || static_cast<int>(runs.size()) < run || runs.front().time_s <= 0.0) return std::nullopt;
  return runs[run - 1].time_s / runs.front().time_s;
}

nlohmann::json ToJson(const CourseResults& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunResult& run : r.runs) {
    runs.push_back({{"run", run.run},
                    {"reached_goal", run.reached_goal},
                    {"time_s", run.time_s},
                    {"path_length_m", run.path_length_m},
                    {"bumper_hits", run.bumper_hits},
                    {"stalls", run.stalls},
                    {"time_in_untraversable_s", run.time_in_untraversable_s},
                    {"plans", run.plans},
                    {"plan_failures", run.plan_failures},
                    {"models", run.models},
                    {"output_digest", run.output_digest},
                    {"final_to_goal_m", run.final_to_goal_m},
                    {"failure", run.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(run.failure)},
                    {"wall_s", run.wall_s},
                    {"realtime_factor", run.realtime_factor}});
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
  return {{"lagr_version", r.lagr_version},
          {"lagr_commit", r.lagr_commit},
          {"world", r.world},
          {"world_path", r.world_path},
          {"mode", r.mode},
          {"components", components},
          {"models_file", r.models_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.models_path)},
          {"start_models", r.start_models},
          {"seed", r.seed},
          {"no_stereo_runs", r.no_stereo_runs},
          {"straight_line_m", r.straight_line_m},
          {"output_digest", r.output_digest},
          {"runs", runs},
          {"ratio_run2_run1", ratio(2)},
          {"ratio_run3_run1", ratio(3)},
          {"ratios_to_run1", ratios}};
}

std::string ToCsv(const CourseResults& r) {
  std::string out =
      "run,reached_goal,time_s,path_length_m,bumper_hits,stalls,time_in_untraversable_s,plans,plan_failures,"
      "models,wall_s,realtime_factor,output_digest\n";
  for (const RunResult& run : r.runs) {
    out += fmt::format("{},{},{:.3f},{:.3f},{},{},{:.3f},{},{},{},{:.3f},{:.2f},{}\n", run.run,
                       run.reached_goal ? 1 : 0, run.time_s, run.path_length_m, run.bumper_hits, run.stalls,
                       run.time_in_untraversable_s, run.plans, run.plan_failures, run.models, run.wall_s,
                       run.realtime_factor, run.output_digest);
  }
  return out;
}

void WriteCourseResults(const CourseResults& results, const std::string& dir) {
  WriteFileAtomically(dir + "/results.json", std::string_view(ToJson(results).dump(2) + "\n"));
  WriteFileAtomically(dir + "/results.csv", std::string_view(ToCsv(results)));
}

}  // namespace lagr::tools
