// `lagr settings [--markdown] [--update-docs DIR]`: every setting of the
// vehicle file and the planner file (and the simulator's code-only options),
// each with its unit, default, range and meaning, from the declarations
// themselves (tools/common/settings.h). Plain: one line per setting.
// --markdown: one table per section in the generated-block markers of
// docs/*.md (tools/common/settings_docs.h). --update-docs DIR rewrites those
// blocks in DIR/*.md; tests/tools/settings_docs_test.cc checks that the docs
// hold exactly what this prints.
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "perception/learner/perception_options.h"
#include "perception/pose/pose_filter.h"
#include "perception/stereo/stereo_options.h"
#include "planner/planner_options.h"
#include "sim/physics/physics_world.h"
#include "sim/render/render_scene.h"
#include "sim/render/renderer.h"
#include "sim/truth/ground_truth.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"
#include "tools/common/settings_docs.h"
#include "tools/lagr/command_registry.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/interface/vehicle_file.h"
#include "vehicle/model/camera_rig_config.h"
#include "vehicle/model/fault_schedule.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/vehicle_config.h"

namespace lagr::tools {
namespace {

// One top-level section of a file and the tables of the declarations that decode it.
struct SectionTables {
  FileSection section;
  std::vector<SettingsTable> tables;
};

struct FileTables {
  std::string title;
  std::vector<SectionTables> sections;
};

template <class... T>
std::vector<SettingsTable> TablesOf() {
  std::vector<SettingsTable> out;
  (
      [&] {
        for (SettingsTable& t : T::Declaration().Tables()) out.push_back(std::move(t));
      }(),
      ...);
  return out;
}

// The tables of every section of `file`, from `by_section`; a section of the
// file with no declaration here, or a declaration of no section, is a bug.
FileTables Catalogue(const SettingsFile& file, std::map<std::string, std::vector<SettingsTable>> by_section) {
  FileTables out{file.name(), {}};
  for (const FileSection& s : file.sections()) {
    auto it = by_section.find(s.name);
    if (it == by_section.end()) throw std::logic_error(fmt::format("lagr settings: no tables for {} section '{}'", file.name(), s.name));
    out.sections.push_back({s, std::move(it->second)});
    by_section.erase(it);
  }
  if (!by_section.empty()) {
    throw std::logic_error(
        fmt::format("lagr settings: '{}' is not a section of the {}", by_section.begin()->first, file.name()));
  }
  return out;
}

std::vector<FileTables> AllTables() {
  std::vector<FileTables> files;
  files.push_back(Catalogue(VehicleFile(), {{"body", TablesOf<vehicle::BodyConfig>()},
                                            {"drive", TablesOf<vehicle::DriveConfig>()},
                                            {"sensors", TablesOf<vehicle::SensorConfig>()},
                                            {"pose_filter", TablesOf<perception::PoseFilterOptions>()},
                                            {"cameras", TablesOf<vehicle::CameraRigConfig>()},
                                            {"perception", TablesOf<perception::PerceptionOptions, perception::StereoOptions>()},
                                            {"calibration", TablesOf<RobotCalibration>()}}));
  files.push_back(Catalogue(planner::PlannerFile(), {{"planner", TablesOf<planner::PlannerOptions>()}}));
  files.push_back(Catalogue(vehicle::FaultFile(), {{"faults", TablesOf<vehicle::FaultSpec>()}}));
  const SettingsFile code("code defaults (the simulator's options, in no file)",
                          {{"physics", "sim/physics/physics_world.h"},
                           {"renderer", "sim/render/renderer.h, sim/render/render_scene.h"},
                           {"true_map", "sim/truth/ground_truth.h"}});
  files.push_back(Catalogue(code, {{"physics", TablesOf<sim::PhysicsOptions>()},
                                   {"renderer", TablesOf<sim::RendererOptions>()},
                                   {"true_map", TablesOf<sim::TrueMapOptions>()}}));
  return files;
}

void PrintPlain(const std::vector<FileTables>& files) {
  for (const FileTables& f : files) {
    fmt::print("# {}\n", f.title);
    for (const SectionTables& s : f.sections) {
      fmt::print("## {}: {}\n", s.section.name, s.section.doc);
      for (const SettingsTable& t : s.tables) fmt::print("{}", PlainListing(t));
    }
    fmt::print("\n");
  }
}

void PrintMarkdown(const std::vector<FileTables>& files) {
  for (const FileTables& f : files) {
    fmt::print("# {}\n\n", f.title);
    for (const SectionTables& s : f.sections) {
      for (const SettingsTable& t : s.tables) {
        fmt::print("{}: {}\n\n{}\n", t.id, t.doc, GeneratedBlock(t.id, MarkdownTable(t)));
      }
    }
  }
}

int UpdateDocs(const std::vector<FileTables>& files, const std::string& dir) {
  std::map<std::string, std::string> bodies;
  for (const FileTables& f : files) {
    for (const SectionTables& s : f.sections) {
      for (const SettingsTable& t : s.tables) bodies[t.id] = MarkdownTable(t);
    }
  }
  if (!std::filesystem::is_directory(dir)) throw ConfigError(fmt::format("--update-docs: '{}' is not a folder", dir));
  std::set<std::string> placed;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".md") continue;
    const std::string path = entry.path().string();
    const std::string text = ReadFileToString(path);
    for (const auto& [id, body] : ParseGeneratedBlocks(text, path)) placed.insert(id);
    const std::string updated = ReplaceGeneratedBlocks(text, bodies, path);
    if (updated != text) {
      WriteFileAtomically(path, updated);
      fmt::print("updated {}\n", path);
    }
  }
  int missing = 0;
  for (const auto& [id, body] : bodies) {
    if (!placed.count(id)) {
      fmt::print(stderr, "lagr settings: no block for table '{}' in {}/*.md\n", id, dir);
      ++missing;
    }
  }
  return missing == 0 ? 0 : 1;
}

CommandRun SetUpSettings(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  auto docs = std::make_shared<std::string>();
  app.add_flag("--markdown", *markdown, "One Markdown table per section, in the block markers of docs/*.md");
  app.add_option("--update-docs", *docs, "Rewrite the generated tables in DIR/*.md (e.g. docs)");
  return [markdown, docs]() {
    const std::vector<FileTables> files = AllTables();
    if (!docs->empty()) return UpdateDocs(files, *docs);
    if (*markdown) {
      PrintMarkdown(files);
    } else {
      PrintPlain(files);
    }
    return 0;
  };
}

const bool kRegistered = RegisterCommand(
    {"settings", "Every setting of the vehicle and planner files with its unit, default, range and meaning",
     &SetUpSettings});

}  // namespace
}  // namespace lagr::tools
