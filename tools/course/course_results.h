// CourseResults: the numbers a three-run course produces, and their files:
// DIR/results.json (schema in docs/course.md) and DIR/results.csv (one row a run).
// Times are simulation seconds; wall_s is the only wall-clock figure.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "tools/course/pose_error_meter.h"
#include "vehicle/model/fault_schedule.h"
#include "sim/world/world.h"
#include "vehicle/model/sensor_faults.h"
#include "vehicle/onboard/learning_components.h"
#include "vehicle/onboard/sensor_health.h"

namespace lagr::tools {

struct RunResult {
  int run = 1;
  bool reached_goal = false;
  double time_s = 0.0;              // simulation time to the goal, or to the time limit
  double path_length_m = 0.0;       // driven, from the true pose
  int bumper_hits = 0;              // rising edges of the bumper
  int stalls = 0;                   // stuck events handled by the reflexes
  double time_in_untraversable_s = 0.0;  // time the footprint centre spent in truly OBSTACLE cells
  bool tipped = false;              // the true tilt passed Referee::kTippedTiltDeg (the vehicle went over)
  double max_roll_deg = 0.0;        // largest true |roll| of the run (Z-Y-X)
  double max_pitch_deg = 0.0;       // largest true |pitch|
  bool tip_detected = false;        // the robot itself ended the run tipped (INS attitude)
  double wall_s = 0.0;
  double realtime_factor = 0.0;     // time_s / wall_s
  int plans = 0;                    // planner calls
  int plan_failures = 0;            // planner calls that found no path in budget
  int models = 0;                   // learner models at the end of the run
  std::string output_digest;        // the course's output digest so far, at the end of this run
  double final_to_goal_m = 0.0;      // true distance from the goal when the run ended
  std::string failure;              // why the simulation ended the run early (the physics diverged); empty if not
  std::vector<Eigen::Vector2d> driven_path_W_m;  // true positions, subsampled (for reports)
  PoseError pose_error;             // the robot's estimate against the truth, at control ticks
  std::vector<vehicle::InjectedFault> faults_injected;  // what the simulator did to the sensors
  onboard::SensorHealth sensor_health;                  // what the robot noticed
  sim::Lighting lighting;                               // the run's light (the course's lighting schedule)
};

struct CourseResults {
  std::string lagr_version;         // of the program that ran the course (tools/common/build_info.h)
  std::string lagr_commit;
  std::string world;
  std::string world_path;
  std::string mode;                 // a preset name (vehicle/onboard/learning_components.h) or custom
  onboard::LearningComponents components = onboard::LearningComponents::All();  // in force
  std::string models_path;          // --models: run 1 started with this file's learner models
  int start_models = 0;             // learner models at the start of run 1 (from --models or --memory)
  std::string models_digest;        // --models: hex FNV-1a 64 of the learner state taken from the file
  uint64_t seed = 0;
  std::vector<int> no_stereo_runs;
  std::vector<RunResult> runs;
  double straight_line_m = 0.0;     // start to goal
  double time_limit_s = 0.0;        // the course's limit per run (simulated seconds)
  std::string output_digest;        // hex FNV-1a of the onboard output (onboard::OnboardStack::output_digest)
  vehicle::FaultSchedule faults;    // the world's faults: and --faults FILE's, in that order
  std::string faults_path;          // --faults FILE
  std::string camera_exposure;      // the cameras' exposure mode in force: the vehicle file's, or --exposure

  // run k time / run 1 time, when both runs exist; nullopt otherwise.
  std::optional<double> RatioToRun1(int run) const;
};

nlohmann::json ToJson(const CourseResults& results);
// A run's lighting as results.json gives it: sun angles in degrees, sky, overcast, shadows.
nlohmann::json ToJson(const sim::Lighting& lighting);
std::string ToCsv(const CourseResults& results);

// Writes DIR/results.json and DIR/results.csv whole.
void WriteCourseResults(const CourseResults& results, const std::string& dir);

}  // namespace lagr::tools
