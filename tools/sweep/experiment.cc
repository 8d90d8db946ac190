#include "tools/sweep/experiment.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tools/common/data_dir.h"
#include "tools/common/lighting_spec.h"
#include "tools/common/yaml_map.h"
#include "tools/generate/course_family.h"
#include "tools/generate/world_yaml.h"
#include "tools/sweep/eval_metrics.h"
#include "tools/sweep/eval_options.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

// A world, mode or experiment name becomes a folder name: keep it plain.
bool IsPlainName(const std::string& s) {
  static const std::regex kPlain("[A-Za-z0-9][A-Za-z0-9._-]*");
  return std::regex_match(s, kPlain);
}

// A file named in the experiment: absolute, or relative to the experiment's folder.
std::string ResolveBeside(const std::string& experiment_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return fs::absolute(fs::path(experiment_file).parent_path() / p).lexically_normal().string();
}

std::vector<int> DecodeSeeds(YamlMap& m, const std::string& key) {
  std::vector<int> seeds;
  if (m.IsMap(key)) {
    YamlMap range = m.RequireMap(key);
    range.RejectUnknownKeys({"from", "to"});
    const int from = range.RequireInt("from", Range::NonNegative());
    const int to = range.RequireInt("to", Range::NonNegative());
    if (to < from) range.Fail("to", fmt::format("{} is below from ({})", to, from));
    if (to - from >= 100000) range.Fail("to", "more than 100000 seeds");
    range.Finish();
    for (int s = from; s <= to; ++s) seeds.push_back(s);
    return seeds;
  }
  seeds = m.GetIntList(key, Range::NonNegative());
  if (seeds.empty()) m.Fail(key, "needs at least one seed: a list [1, 2] or a range {from: 1, to: 8}");
  std::vector<int> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end()) m.Fail(key, fmt::format("seed {} appears twice", *dup));
  return seeds;
}

// `{family: barrier, seeds: {from: 1001, to: 1008}}`: one world a seed, named FAMILY-SEED.
std::vector<ExperimentWorld> DecodeGeneratedWorlds(YamlMap& m) {
  m.RejectUnknownKeys({"family", "seeds"});
  const std::string family = m.RequireString("family");
  const std::vector<std::string> families = generate::CourseFamilyNames();
  if (std::find(families.begin(), families.end(), family) == families.end()) {
    m.Fail("family", fmt::format("no course family '{}'; the families are: {}", family, fmt::join(families, ", ")));
  }
  if (!m.Has("seeds")) m.FailHere("missing required key 'seeds' (the generator's seeds: [1001, 1002] or {from: 1001, to: 1008})");
  std::vector<ExperimentWorld> worlds;
  // Whole numbers decode up to 2e9, which is kMaxGeneratorSeed: every seed here generates.
  for (int seed : DecodeSeeds(m, "seeds")) {
    ExperimentWorld w;
    w.family = family;
    w.generator_seed = static_cast<uint64_t>(seed);
    w.name = fmt::format("{}-{}", family, seed);
    w.argument = GeneratedWorldFile(w.name);
    worlds.push_back(std::move(w));
  }
  m.Finish();
  return worlds;
}

std::vector<ExperimentWorld> DecodeWorlds(YamlMap& root) {
  if (!root.Has("worlds")) root.FailHere("missing required key 'worlds'");
  std::vector<ExperimentWorld> worlds;
  for (YamlListItem& item : root.GetScalarOrMapList("worlds")) {
    const auto fail = [&](const std::string& what) {
      throw ConfigError(fmt::format("{}: {}: {}", item.location, item.name, what));
    };
    if (item.map) {
      for (ExperimentWorld& g : DecodeGeneratedWorlds(*item.map)) {
        for (const ExperimentWorld& other : worlds) {
          if (other.name == g.name) fail(fmt::format("a second world named '{}'", g.name));
        }
        worlds.push_back(std::move(g));
      }
      continue;
    }
    if (!item.scalar || item.scalar->empty()) fail("expected a world name, a world file or {family: F, seeds: S}");
    const std::string& w = *item.scalar;
    ExperimentWorld world;
    const bool bare = w.find('/') == std::string::npos && fs::path(w).extension() != ".yaml";
    if (bare) {
      if (!fs::is_regular_file(DataPath("worlds/" + w + ".yaml"))) {
        fail(fmt::format("no world '{}' in {}/worlds", w, DataDir()));
      }
      world.name = w;
      world.argument = w;
    } else {
      world.argument = ResolveBeside(root.file(), w);
      if (!fs::is_regular_file(world.argument)) fail(fmt::format("no world file {}", world.argument));
      if (world.argument.find_first_of("\t\n") != std::string::npos) fail("a path with a tab or a line break");
      world.name = fs::path(w).stem().string();
    }
    if (!IsPlainName(world.name) || world.name == "all") {
      fail(fmt::format("'{}' cannot name a folder (letters, digits, . _ -; not 'all')", world.name));
    }
    for (const ExperimentWorld& other : worlds) {
      if (other.name == world.name) fail(fmt::format("a second world named '{}'", world.name));
    }
    worlds.push_back(std::move(world));
  }
  if (worlds.empty()) root.Fail("worlds", "needs at least one world");
  return worlds;
}

// `models_from: {world: W, mode: M}` of a mode item; checked against the
// other modes once all are read (CheckModelsSources).
ModelsSource DecodeModelsSource(YamlMap& m, const std::vector<ExperimentWorld>& worlds) {
  m.RejectUnknownKeys({"world", "mode"});
  ModelsSource source;
  source.world = m.RequireString("world");
  if (std::none_of(worlds.begin(), worlds.end(), [&](const ExperimentWorld& w) { return w.name == source.world; })) {
    m.Fail("world", fmt::format("'{}' is not a world of this experiment", source.world));
  }
  source.mode = m.RequireString("mode");
  m.Finish();
  return source;
}

std::vector<ExperimentMode> DecodeModes(YamlMap& root, const std::optional<std::vector<int>>& seeds,
                                        const std::vector<ExperimentWorld>& worlds,
                                        const std::vector<std::string>& mode_names,
                                        const std::vector<std::string>& course_flags) {
  if (!root.Has("modes")) root.FailHere("missing required key 'modes'");
  std::vector<ExperimentMode> modes;
  std::vector<std::string> locations;  // of each mode's item, for the models_from checks
  for (YamlListItem& item : root.GetScalarOrMapList("modes")) {
    const auto fail = [&](const std::string& what) {
      throw ConfigError(fmt::format("{}: {}: {}", item.location, item.name, what));
    };
    ExperimentMode mode;
    std::string source_location;  // "file:line:col: modes[2].models_from.mode"
    if (item.scalar) {
      mode.name = *item.scalar;
      if (!seeds) fail("no seeds: give the experiment 'seeds', or this mode {name: ..., seeds: ...}");
      mode.seeds = *seeds;
    } else {
      YamlMap& m = *item.map;
      m.RejectUnknownKeys({"name", "seeds", "preset", "models_from", "planner", "vehicle"});
      mode.name = m.RequireString("name");
      if (m.Has("seeds")) {
        mode.seeds = DecodeSeeds(m, "seeds");
      } else if (seeds) {
        mode.seeds = *seeds;
      } else {
        m.FailHere("no seeds: give the experiment 'seeds', or this mode its own");
      }
      mode.preset = m.GetString("preset", "");
      if (std::optional<YamlMap> source = m.GetMap("models_from")) {
        mode.models_from = DecodeModelsSource(*source, worlds);
        source_location = fmt::format("{}: {}.models_from.mode", source->Location("mode"), item.name);
      }
      for (const char* key : {"planner", "vehicle"}) {
        if (!m.Has(key)) continue;
        const std::string flag = std::string("--") + key;
        if (std::find(course_flags.begin(), course_flags.end(), flag) != course_flags.end()) {
          m.Fail(key, fmt::format("course_options gives every mode a {} file already; give it in one place", key));
        }
        mode.course_flags.insert(mode.course_flags.end(), {flag, DecodeFileOption(m, key)});
      }
      m.Finish();
    }
    if (!IsPlainName(mode.name)) fail(fmt::format("'{}' cannot name a folder (letters, digits, . _ -)", mode.name));
    const std::string& preset = mode.course_mode();
    if (!mode_names.empty() && std::find(mode_names.begin(), mode_names.end(), preset) == mode_names.end()) {
      fail(fmt::format("no mode '{}'; the modes are: {}", preset, fmt::join(mode_names, ", ")));
    }
    for (const ExperimentMode& other : modes) {
      if (other.name == mode.name) fail(fmt::format("mode '{}' appears twice", mode.name));
    }
    locations.push_back(source_location);
    modes.push_back(std::move(mode));
  }
  if (modes.empty()) root.Fail("modes", "needs at least one mode");
  // A models source is a mode of this experiment that learns from scratch, at
  // every seed of the mode that takes its models.
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (!modes[i].models_from) continue;
    const auto fail = [&](const std::string& what) {
      throw ConfigError(fmt::format("{}: {}", locations[i], what));
    };
    const ModelsSource& source = *modes[i].models_from;
    const auto it = std::find_if(modes.begin(), modes.end(), [&](const ExperimentMode& m) { return m.name == source.mode; });
    if (it == modes.end()) fail(fmt::format("'{}' is not a mode of this experiment", source.mode));
    if (it->name == modes[i].name) fail("a mode cannot take its models from itself");
    if (it->models_from) fail(fmt::format("'{}' takes its own models from another mode; name a mode that learns from scratch", source.mode));
    for (int seed : modes[i].seeds) {
      if (std::find(it->seeds.begin(), it->seeds.end(), seed) == it->seeds.end()) {
        fail(fmt::format("'{}' has no seed {} (a cell takes the models of the source cell at its own seed)", source.mode, seed));
      }
    }
  }
  return modes;
}

// course_options -> `lagr course` flags, in a fixed order whatever the file's.
void DecodeCourseOptions(YamlMap& root, const std::vector<std::string>& exposure_modes, Experiment& x) {
  std::vector<std::string>& flags = x.course_flags;
  const int runs = x.runs;
  std::optional<YamlMap> o = root.GetMap("course_options");
  if (!o) return;
  o->RejectUnknownKeys({"stereo", "no_stereo", "render_threads", "vehicle", "planner", "faults", "trace",
                        "record", "snapshots", "report", "shadows", "exposure", "lighting"});
  if (o->Has("stereo")) flags.insert(flags.end(), {"--stereo", o->GetEnum("stereo", "sgbm", {"sgbm", "ideal"})});
  if (o->Has("shadows")) flags.insert(flags.end(), {"--shadows", o->GetBool("shadows", false) ? "on" : "off"});
  if (o->Has("exposure")) {
    const std::string mode = exposure_modes.empty() ? o->GetString("exposure", "")
                                                    : o->GetEnum("exposure", exposure_modes.front(), exposure_modes);
    flags.insert(flags.end(), {"--exposure", mode});
  }
  if (o->Has("lighting")) {
    // The course's own syntax here; the sun's height at each world's latitude
    // is the program's to check (Experiment::course_lighting).
    x.course_lighting = o->GetString("lighting", "");
    x.course_lighting_location = o->Location("lighting");
    if (x.course_lighting.find_first_of("\t\n") != std::string::npos) o->Fail("lighting", "a tab or a line break");
    try {
      ParseLightingSpec(x.course_lighting);
    } catch (const ConfigError& e) {
      o->Fail("lighting", e.what());
    }
    flags.insert(flags.end(), {"--lighting", x.course_lighting});
  }
  if (o->Has("no_stereo")) {
    const std::vector<int> r = o->GetIntList("no_stereo", Range::Closed(1, runs));
    if (!r.empty()) flags.insert(flags.end(), {"--no-stereo", fmt::format("{}", fmt::join(r, ","))});
  }
  if (o->Has("render_threads")) {
    flags.insert(flags.end(), {"--render-threads", std::to_string(o->GetInt("render_threads", 1, Range::Closed(1, 16)))});
  }
  for (const char* key : {"vehicle", "planner", "faults"}) {
    if (o->Has(key)) flags.insert(flags.end(), {std::string("--") + key, DecodeFileOption(*o, key)});
  }
  if (o->GetBool("trace", false)) flags.push_back("--trace");
  if (o->GetBool("record", false)) flags.push_back("--record");
  if (o->Has("snapshots")) flags.insert(flags.end(), {"--snapshots", fmt::format("{}", o->Get("snapshots", 0.0, Range::NonNegative()))});
  if (!o->GetBool("report", true)) flags.push_back("--no-report");
  o->Finish();
}

// An expectation of task eval: `{world: W | FAMILY-* | all, metric: M, on: ..., at_least/at_most}`.
Expectation DecodeEvalExpectation(YamlMap& e, const Experiment& x) {
  e.RejectUnknownKeys({"world", "mode", "metric", "on", "at_most", "at_least"});
  Expectation out;
  out.location = e.Location("");
  out.world = e.RequireString("world");
  const std::vector<std::string> groups = x.EvalGroups();
  if (out.world != "all" && std::find(groups.begin(), groups.end(), out.world) == groups.end()) {
    e.Fail("world", fmt::format("'{}' is not a world group of this experiment (one of: {}; or all)", out.world,
                                fmt::join(groups, ", ")));
  }
  out.mode = e.GetString("mode", kEvalModeName);
  if (out.mode != kEvalModeName) e.Fail("mode", fmt::format("an experiment of task eval has the one mode '{}'", kEvalModeName));
  out.metric = e.RequireString("metric");
  if (!FindEvalMetric(out.metric)) {
    e.Fail("metric", fmt::format("'{}' is not one of: {}", out.metric, fmt::join(EvalMetricNames(), ", ")));
  }
  out.on = e.GetEnum("on", "iqm", {"iqm", "median", "ci_lower", "ci_upper"});
  if (e.Has("at_most")) out.at_most = e.Get("at_most", 0.0);
  if (e.Has("at_least")) out.at_least = e.Get("at_least", 0.0);
  if (!out.at_most && !out.at_least) e.FailHere("needs at_most or at_least (or both)");
  e.Finish();
  return out;
}

Expectation DecodeExpectation(YamlMap& e, const Experiment& x) {
  e.RejectUnknownKeys({"world", "mode", "metric", "run", "baseline", "on", "at_most", "at_least"});
  Expectation out;
  out.location = e.Location("");
  out.world = e.RequireString("world");
  if (out.world != "all" && !x.HasWorld(out.world)) {
    e.Fail("world", fmt::format("'{}' is not a world of this experiment, nor 'all'", out.world));
  }
  out.mode = e.RequireString("mode");
  if (!x.FindMode(out.mode)) e.Fail("mode", fmt::format("'{}' is not a mode of this experiment", out.mode));
  out.metric = e.RequireString("metric");
  static const std::regex kRunRatio("run([0-9]+)_over_run1");
  std::smatch match;
  std::vector<std::string> on_allowed;
  bool takes_run = true, takes_baseline = false;
  if (out.metric == "reached_goal_rate") {
    on_allowed = {"value", "ci_lower", "ci_upper"};
  } else if (out.metric == "time_s") {
    on_allowed = {"iqm", "median", "ci_lower", "ci_upper"};
    if (out.world == "all") e.Fail("world", "time_s is taken per world (times of different worlds do not pool)");
  } else if (std::regex_match(out.metric, match, kRunRatio)) {
    on_allowed = {"iqm", "median", "ci_lower", "ci_upper"};
    takes_run = false;
    const int k = std::stoi(match[1].str().substr(0, 6));
    if (k < 2 || k > x.runs) e.Fail("metric", fmt::format("run {} is not in 2..{} (runs)", k, x.runs));
    out.run = k;
  } else if (out.metric == "time_ratio") {
    on_allowed = {"iqm", "median", "ci_lower", "ci_upper"};
    takes_baseline = true;
  } else if (out.metric == "probability_of_improvement") {
    on_allowed = {"value", "ci_lower", "ci_upper"};
    takes_baseline = true;
  } else {
    e.Fail("metric", fmt::format("'{}' is not one of: reached_goal_rate, time_s, runK_over_run1 (K = 2..{}), "
                                 "time_ratio, probability_of_improvement",
                                 out.metric, x.runs));
  }
  if (e.Has("run")) {
    if (!takes_run) e.Fail("run", "the run is in the metric's name");
    out.run = e.GetInt("run", 0, Range::Closed(1, x.runs));
  }
  if (takes_baseline) {
    out.baseline = e.RequireString("baseline");
    if (!x.FindMode(out.baseline)) e.Fail("baseline", fmt::format("'{}' is not a mode of this experiment", out.baseline));
    if (out.baseline == out.mode) e.Fail("baseline", "must be another mode than 'mode'");
  } else if (e.Has("baseline")) {
    e.Fail("baseline", fmt::format("{} compares no modes", out.metric));
  }
  out.on = e.GetEnum("on", on_allowed.front(), on_allowed);
  if (e.Has("at_most")) out.at_most = e.Get("at_most", 0.0);
  if (e.Has("at_least")) out.at_least = e.Get("at_least", 0.0);
  if (!out.at_most && !out.at_least) e.FailHere("needs at_most or at_least (or both)");
  e.Finish();
  return out;
}

}  // namespace

std::string Expectation::Describe() const {
  std::string s = fmt::format("{}/{}: {}", world, mode, metric);
  if (run > 0 && metric.find("_over_run1") == std::string::npos) s += fmt::format(" run {}", run);
  if (!baseline.empty()) s += fmt::format(" vs {}", baseline);
  s += fmt::format(" ({})", on);
  if (at_least) s += fmt::format(" >= {}", *at_least);
  if (at_least && at_most) s += " and";
  if (at_most) s += fmt::format(" <= {}", *at_most);
  return s;
}

const ExperimentMode* Experiment::FindMode(const std::string& mode_name) const {
  for (const ExperimentMode& m : modes) {
    if (m.name == mode_name) return &m;
  }
  return nullptr;
}

bool Experiment::HasWorld(const std::string& world_name) const {
  return std::any_of(worlds.begin(), worlds.end(), [&](const ExperimentWorld& w) { return w.name == world_name; });
}

Experiment LoadExperiment(const std::string& path, const std::vector<std::string>& mode_names,
                          const std::vector<std::string>& feature_names,
                          const std::vector<std::string>& exposure_modes) {
  YamlMap root = YamlMap::LoadFile(path);
  root.RejectUnknownKeys({"name", "description", "task", "worlds", "modes", "seeds", "runs", "timeout_s",
                          "course_options", "eval", "expect"});
  Experiment x;
  x.file = path;
  x.name = root.GetString("name", fs::path(path).stem().string());
  if (!IsPlainName(x.name)) root.Fail("name", fmt::format("'{}' is not a plain name (letters, digits, . _ -)", x.name));
  root.GetString("description", "");
  x.task = root.GetEnum("task", "course", {"course", "eval"}) == "eval" ? ExperimentTask::kEval : ExperimentTask::kCourse;
  const bool eval = x.task == ExperimentTask::kEval;
  if (eval) {
    // An evaluation is one drive with the vehicle file's learner: no modes, no runs, no course options.
    for (const char* key : {"modes", "runs", "course_options"}) {
      if (root.Has(key)) {
        root.Fail(key, "not with task: eval (`lagr eval` drives once, in learn mode, with the vehicle file's learner; "
                       "each world x seed is one cell; its options go in `eval:`)");
      }
    }
    x.runs = 1;
  } else if (root.Has("eval")) {
    root.Fail("eval", "only with task: eval (a course's options are course_options)");
  }
  x.runs = root.GetInt("runs", x.runs, Range::Closed(1, 20));
  x.timeout_s = root.Get("timeout_s", x.timeout_s, Range::Positive());
  std::optional<std::vector<int>> seeds;
  if (root.Has("seeds")) seeds = DecodeSeeds(root, "seeds");
  x.worlds = DecodeWorlds(root);
  if (eval) {
    if (!seeds) root.FailHere("missing required key 'seeds' (the pixel sampling's seeds, `lagr eval --seed`)");
    x.modes = {ExperimentMode{kEvalModeName, *seeds}};
    x.eval_flags = DecodeEvalOptions(root, feature_names);
  } else {
    DecodeCourseOptions(root, exposure_modes, x);
    x.modes = DecodeModes(root, seeds, x.worlds, mode_names, x.course_flags);
  }
  for (YamlMap& e : root.GetMapList("expect")) {
    x.expectations.push_back(eval ? DecodeEvalExpectation(e, x) : DecodeExpectation(e, x));
  }
  root.Finish();
  return x;
}

const char* ToString(ExperimentTask task) { return task == ExperimentTask::kEval ? "eval" : "course"; }

std::string FamilyGroupName(const std::string& family) { return family + "-*"; }

std::vector<std::string> Experiment::EvalGroups() const {
  std::vector<std::string> groups;
  for (const ExperimentWorld& w : worlds) {
    const std::string g = w.generated() ? FamilyGroupName(w.family) : w.name;
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  if (groups.size() > 1) groups.push_back("all");
  return groups;
}

std::string DecodeFileOption(YamlMap& m, const std::string& key) {
  const std::string path = ResolveBeside(m.file(), m.GetString(key, ""));
  if (!fs::is_regular_file(path)) m.Fail(key, fmt::format("no file {}", path));
  if (path.find_first_of("\t\n") != std::string::npos) m.Fail(key, "a path with a tab or a line break");
  return path;
}

std::string GeneratedWorldFile(const std::string& name) {
  return fmt::format("{}/worlds/{}.yaml", kSweepDirPlaceholder, name);
}

void WriteGeneratedWorlds(const Experiment& x, const std::string& sweep_dir) {
  for (const ExperimentWorld& w : x.worlds) {
    if (!w.generated()) continue;
    generate::WriteGeneratedWorld(w.family, w.generator_seed, (fs::path(sweep_dir) / "worlds" / (w.name + ".yaml")).string());
  }
}

}  // namespace lagr::tools
