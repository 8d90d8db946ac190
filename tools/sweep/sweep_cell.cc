#include "tools/sweep/sweep_cell.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::tools {

namespace {

std::string CellDir(const std::string& world, const std::string& mode, int seed) {
  return fmt::format("cells/{}/{}/seed-{}", world, mode, seed);
}

bool IsModelsSource(const Experiment& x, const std::string& world, const std::string& mode) {
  return std::any_of(x.modes.begin(), x.modes.end(), [&](const ExperimentMode& m) {
    return m.models_from && m.models_from->world == world && m.models_from->mode == mode;
  });
}

// "{sweep}/cells/W/M/seed-N/memory.lagrmem" -> "cells/W/M/seed-N"; "" for other paths.
std::string SourceDirOfModelsPath(const std::string& path) {
  const std::string prefix = std::string(kSweepDirPlaceholder) + "/";
  const std::string suffix = std::string("/") + kCellMemoryFile;
  if (path.size() <= prefix.size() + suffix.size() || path.rfind(prefix, 0) != 0 ||
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return "";
  }
  return path.substr(prefix.size(), path.size() - prefix.size() - suffix.size());
}

std::string SourceDirOfArguments(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--models") return SourceDirOfModelsPath(args[i + 1]);
  }
  return "";
}

std::string FillPlaceholder(const std::string& arg, const std::string& placeholder, const std::string& value) {
  if (arg == placeholder || arg.rfind(placeholder + "/", 0) == 0) return value + arg.substr(placeholder.size());
  return arg;
}

// Task eval: each world x seed, `lagr eval WORLD --seed N --quiet` and the `eval:` flags.
std::vector<SweepCell> ExpandEvalCells(const Experiment& x) {
  std::vector<SweepCell> cells;
  for (const ExperimentWorld& world : x.worlds) {
    for (int seed : x.modes.at(0).seeds) {
      SweepCell c;
      c.index = static_cast<int>(cells.size());
      c.world = world.name;
      c.mode = kEvalModeName;
      c.seed = seed;
      c.dir = CellDir(world.name, kEvalModeName, seed);
      c.course_args = {"eval", world.argument, "--seed", std::to_string(seed), "--quiet"};
      c.course_args.insert(c.course_args.end(), x.eval_flags.begin(), x.eval_flags.end());
      cells.push_back(std::move(c));
    }
  }
  return cells;
}

}  // namespace

bool IsEvalCell(const SweepCell& cell) { return !cell.course_args.empty() && cell.course_args.front() == "eval"; }

const char* CellResultFile(const SweepCell& cell) { return IsEvalCell(cell) ? "eval.json" : "results.json"; }

std::vector<SweepCell> ExpandCells(const Experiment& x) {
  if (x.task == ExperimentTask::kEval) return ExpandEvalCells(x);
  std::vector<SweepCell> cells;
  for (const ExperimentWorld& world : x.worlds) {
    for (const ExperimentMode& mode : x.modes) {
      if (mode.models_from && mode.models_from->world == world.name) continue;
      for (int seed : mode.seeds) {
        SweepCell c;
        c.index = static_cast<int>(cells.size());
        c.world = world.name;
        c.mode = mode.name;
        c.seed = seed;
        c.dir = CellDir(world.name, mode.name, seed);
        c.course_args = {"course", world.argument, "--mode", mode.course_mode(), "--seed", std::to_string(seed),
                         "--runs", std::to_string(x.runs), "--quiet"};
        if (IsModelsSource(x, world.name, mode.name)) {
          c.course_args.insert(c.course_args.end(),
                               {"--memory", fmt::format("{}/{}", kCellOutPlaceholder, kCellMemoryFile)});
        }
        if (mode.models_from) {
          c.models_source_dir = CellDir(mode.models_from->world, mode.models_from->mode, seed);
          c.course_args.insert(c.course_args.end(),
                               {"--models", fmt::format("{}/{}/{}", kSweepDirPlaceholder, c.models_source_dir,
                                                        kCellMemoryFile)});
        }
        c.course_args.insert(c.course_args.end(), x.course_flags.begin(), x.course_flags.end());
        c.course_args.insert(c.course_args.end(), mode.course_flags.begin(), mode.course_flags.end());
        cells.push_back(std::move(c));
      }
    }
  }
  return cells;
}

std::vector<std::string> LaunchArguments(const SweepCell& cell, const std::string& sweep_dir,
                                         const std::string& out_dir) {
  std::filesystem::path sweep_path = std::filesystem::absolute(sweep_dir).lexically_normal();
  if (sweep_path.filename().empty()) sweep_path = sweep_path.parent_path();  // "out/" -> ".../out"
  const std::string sweep_abs = sweep_path.string();
  std::vector<std::string> args;
  for (const std::string& a : cell.course_args) {
    args.push_back(FillPlaceholder(FillPlaceholder(a, kCellOutPlaceholder, out_dir), kSweepDirPlaceholder, sweep_abs));
  }
  args.insert(args.end(), {"--out", out_dir});
  return args;
}

std::string CellsTsv(const std::vector<SweepCell>& cells) {
  std::string out = "# index\tworld\tmode\tseed\tdir\tlagr arguments...\n";
  for (const SweepCell& c : cells) {
    out += fmt::format("{}\t{}\t{}\t{}\t{}", c.index, c.world, c.mode, c.seed, c.dir);
    for (const std::string& a : c.course_args) out += "\t" + a;
    out += "\n";
  }
  return out;
}

std::vector<SweepCell> ParseCellsTsv(const std::string& text, const std::string& file) {
  std::vector<SweepCell> cells;
  std::istringstream in(text);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1) {
      fields.push_back(line.substr(start, tab - start));
    }
    fields.push_back(line.substr(start));
    const auto fail = [&](const std::string& what) {
      throw ConfigError(fmt::format("{}:{}: {}", file, line_number, what));
    };
    if (fields.size() < 7) fail("expected index, world, mode, seed, dir and the lagr arguments, tab-separated");
    SweepCell c;
    try {
      c.index = std::stoi(fields[0]);
      c.seed = std::stoi(fields[3]);
    } catch (const std::exception&) {
      fail("index and seed must be whole numbers");
    }
    if (c.index != static_cast<int>(cells.size())) fail(fmt::format("index {} out of order", c.index));
    c.world = fields[1];
    c.mode = fields[2];
    c.dir = fields[4];
    c.course_args.assign(fields.begin() + 5, fields.end());
    if (c.course_args.front() != "course" && c.course_args.front() != "eval") {
      fail("the lagr arguments must start with 'course' or 'eval'");
    }
    c.models_source_dir = SourceDirOfArguments(c.course_args);
    cells.push_back(std::move(c));
  }
  return cells;
}

}  // namespace lagr::tools
