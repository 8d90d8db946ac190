// Experiment: what `lagr sweep` runs and checks, decoded strictly from an
// experiment file (docs/experiments.md, key by key): worlds x modes x seeds,
// each cell one `lagr course` of `runs` runs with the same course options, and
// expectations on the summary (course tests for users). An experiment of
// `task: eval` runs `lagr eval` instead (the learner scored against the true
// labels): no modes -- each world x seed is one cell of the one mode `eval`,
// the seed being the pixel sampling's -- and the `eval:` options
// (eval_options.h) in place of `runs` and `course_options`.
//
// Modes are strings handed to `lagr course --mode` unchecked: the course knows
// which modes (and component presets) exist, and a cell with an unknown one
// fails like any other (its failed.json holds the course's message).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/common/yaml_map.h"

namespace lagr::tools {

// Where a mode's run 1 takes its learner's models from: the cell of another
// mode on one world of the experiment, at the same seed (`lagr course
// --models`, that cell's memory file). Learn there, drive here.
struct ModelsSource {
  std::string world;  // an experiment world's name
  std::string mode;   // an experiment mode's name, itself without a models source
};

struct ExperimentMode {
  std::string name;        // the cells' folder and the summary's name for this mode
  std::vector<int> seeds;  // this mode's seeds (the experiment's, unless the mode names its own)
  std::string preset{};    // passed to `lagr course --mode`; empty: the name
  std::optional<ModelsSource> models_from{};  // run 1 starts with these models, not cold
  // The mode's own planner and vehicle files as `lagr course` flags
  // (--planner PATH, --vehicle PATH; absolute), after course_options' flags.
  std::vector<std::string> course_flags{};

  const std::string& course_mode() const { return preset.empty() ? name : preset; }
  // The mode is its preset changed (other models to start from, its own
  // planner or vehicle file): the summary pairs it with the preset as shipped.
  bool varies_preset() const { return models_from.has_value() || !course_flags.empty(); }
};

// Placeholders in a cell's arguments, filled in when the cell is launched
// (LaunchArguments, tools/sweep/sweep_cell.h): the folder the course writes
// into (a temporary one, renamed into place when it succeeds), and the sweep
// folder's absolute path. They keep cell.json and cells.tsv the same wherever
// the sweep runs, so kept cells resume in another folder.
inline constexpr const char* kCellOutPlaceholder = "{out}";
inline constexpr const char* kSweepDirPlaceholder = "{sweep}";

struct ExperimentWorld {
  std::string name;      // the cell folder's name: the world's name, its file's stem, or FAMILY-SEED
  // What `lagr course` is given: a bare name, an absolute path, or for a
  // generated world "{sweep}/worlds/NAME.yaml" (GeneratedWorldFile).
  std::string argument;
  // A generated world (`{family: F, seeds: ...}` in the file, tools/generate/):
  // its family and generator seed; WriteGeneratedWorlds writes its file.
  std::string family{};  // empty for a world file
  uint64_t generator_seed = 0;
  bool generated() const { return !family.empty(); }
};

// What each cell of an experiment runs: `lagr course` (the default) or `lagr eval`.
enum class ExperimentTask { kCourse, kEval };
const char* ToString(ExperimentTask task);

// The one mode of an experiment of task eval: its cells' folders are DIR/cells/W/eval/seed-N.
inline constexpr const char* kEvalModeName = "eval";

// The group of every generated world of `family` in a summary of task eval: "FAMILY-*".
std::string FamilyGroupName(const std::string& family);

// One expectation on the summary; see docs/experiments.md for the metrics.
struct Expectation {
  std::string world;     // a world's name, or "all" (every world together); task eval: also "FAMILY-*"
  std::string mode;      // task eval: "eval"
  std::string metric;    // reached_goal_rate | time_s | runK_over_run1 | time_ratio | probability_of_improvement;
                         // task eval: a metric of EvalMetrics() (eval_metrics.h)
  int run = 0;           // the run index the metric is taken at (0: see docs; time metrics default to the last)
  std::string baseline;  // the other mode, for time_ratio and probability_of_improvement
  std::string on;        // iqm | median | value | ci_lower | ci_upper
  std::optional<double> at_most;
  std::optional<double> at_least;
  std::string location;  // "file:line:col" of the item, for messages

  // "barrier/learn: run3_over_run1 (ci_upper) <= 0.5"
  std::string Describe() const;
};

struct Experiment {
  std::string name;  // default: the file's stem
  std::string file;  // the experiment file as given
  ExperimentTask task = ExperimentTask::kCourse;
  std::vector<ExperimentWorld> worlds;
  std::vector<ExperimentMode> modes;      // task eval: the one mode "eval", with the experiment's seeds
  int runs = 3;                           // task eval: 1 (one drive)
  double timeout_s = 3600.0;              // per cell, wall clock
  std::vector<std::string> course_flags;  // course_options as `lagr course` flags
  // course_options.lighting as given and its "file:line:col" (empty: none):
  // the program checks the sun of each entry at each world's latitude
  // (the sweep library loads no world).
  std::string course_lighting;
  std::string course_lighting_location;
  std::vector<std::string> eval_flags;    // task eval: the `eval:` options as `lagr eval` flags
  std::vector<Expectation> expectations;

  const ExperimentMode* FindMode(const std::string& name) const;
  bool HasWorld(const std::string& name) const;
  // Task eval: the world groups its summary reports, in the worlds' order:
  // each world file alone, the generated worlds of one family together
  // (FamilyGroupName), then "all" when there is more than one group.
  std::vector<std::string> EvalGroups() const;
};

// Reads and validates an experiment file; throws ConfigError naming
// file:line:col and the key. A mode must be one of mode_names when that is
// not empty (the sweep library does not know the onboard presets; the
// program passes them, so a misspelt mode fails here, not in every cell);
// likewise `eval: {features: ...}` one of feature_names (`lagr eval
// --features`'s settings), and `course_options.exposure` one of
// exposure_modes (the camera's, sim::ExposureModeNames()).
// `course_options.lighting` is checked with the course's syntax
// (tools/common/lighting_spec.h).
Experiment LoadExperiment(const std::string& path, const std::vector<std::string>& mode_names = {},
                          const std::vector<std::string>& feature_names = {},
                          const std::vector<std::string>& exposure_modes = {});

// A file named by `key` of `m`, relative to the experiment file's folder
// (or absolute), as an absolute path; throws ConfigError at the key when it
// is not a file or holds a tab or a line break.
std::string DecodeFileOption(YamlMap& m, const std::string& key);

// The file of generated world `name` in the sweep folder: "{sweep}/worlds/NAME.yaml".
std::string GeneratedWorldFile(const std::string& name);

// Writes the file of every generated world of `x` into SWEEP_DIR/worlds/,
// whole; a file that is there is rewritten with the same bytes.
void WriteGeneratedWorlds(const Experiment& x, const std::string& sweep_dir);

}  // namespace lagr::tools
