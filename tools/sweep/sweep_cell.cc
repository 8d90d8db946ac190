#include "tools/sweep/sweep_cell.h"

#include <sstream>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::tools {

std::vector<SweepCell> ExpandCells(const Experiment& x) {
  std::vector<SweepCell> cells;
  for (const ExperimentWorld& world : x.worlds) {
    for (const ExperimentMode& mode : x.modes) {
      for (int seed : mode.seeds) {
        SweepCell c;
        c.index = static_cast<int>(cells.size());
        c.world = world.name;
        c.mode = mode.name;
        c.seed = seed;
        c.dir = fmt::format("cells/{}/{}/seed-{}", world.name, mode.name, seed);
        c.course_args = {"course", world.argument, "--mode", mode.name, "--seed", std::to_string(seed),
                         "--runs", std::to_string(x.runs), "--quiet"};
        c.course_args.insert(c.course_args.end(), x.course_flags.begin(), x.course_flags.end());
        cells.push_back(std::move(c));
      }
    }
  }
  return cells;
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
    if (c.course_args.front() != "course") fail("the lagr arguments must start with 'course'");
    cells.push_back(std::move(c));
  }
  return cells;
}

}  // namespace lagr::tools
