#include "tools/drive/wheel_command_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

std::string Trim(const std::string& s, size_t* lead) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  if (lead) *lead = b;
  return s.substr(b, e - b);
}

}  // namespace

WheelCommandScript WheelCommandScript::LoadFile(const std::string& path) {
  std::string text;
  try {
    text = ReadFileToString(path);
  } catch (const std::exception& e) {
    throw ConfigError(fmt::format("{}: cannot read the command file: {}", path, e.what()));
  }
  return Parse(text, path);
}

WheelCommandScript WheelCommandScript::Parse(const std::string& text, const std::string& file) {
  static const char* kNames[3] = {"t_s", "left_mps", "right_mps"};
  WheelCommandScript script;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string body = Trim(line, nullptr);
    if (body.empty() || body[0] == '#') continue;
    // Split on commas, remembering each field's 1-based column.
    std::vector<std::pair<std::string, int>> fields;
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      size_t lead = 0;
      std::string trimmed = Trim(raw, &lead);  // sets lead: must run before the column is computed
      fields.emplace_back(std::move(trimmed), static_cast<int>(start + lead) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (!header_seen) {
      for (int i = 0; i < 3; ++i) {
        if (fields.size() != 3 || fields[static_cast<size_t>(i)].first != kNames[i]) {
          throw ConfigError(fmt::format("{}:{}:1: header: expected 't_s,left_mps,right_mps', got '{}'", file,
                                        line_no, body));
        }
      }
      header_seen = true;
      continue;
    }
    if (fields.size() != 3) {
      const int col = fields.size() > 3 ? fields[3].second : static_cast<int>(line.size()) + 1;
      throw ConfigError(fmt::format("{}:{}:{}: expected 3 fields (t_s,left_mps,right_mps), got {}", file, line_no,
                                    col, fields.size()));
    }
    double v[3];
    for (int i = 0; i < 3; ++i) {
      const auto& [s, col] = fields[static_cast<size_t>(i)];
      const char* b = s.data();
      const char* e = s.data() + s.size();
      const auto [ptr, ec] = std::from_chars(b, e, v[i]);
      if (s.empty() || ec != std::errc() || ptr != e || !std::isfinite(v[i])) {
        throw ConfigError(fmt::format("{}:{}:{}: {}: '{}' is not a finite number", file, line_no, col, kNames[i], s));
      }
    }
    const int t_col = fields[0].second;
    if (v[0] < 0) {
      throw ConfigError(fmt::format("{}:{}:{}: t_s: {} must be >= 0", file, line_no, t_col, v[0]));
    }
    if (!script.rows_.empty() && v[0] <= script.rows_.back().t_s) {
      throw ConfigError(fmt::format("{}:{}:{}: t_s: {} must be greater than the previous row's {}", file, line_no,
                                    t_col, v[0], script.rows_.back().t_s));
    }
    script.rows_.push_back({v[0], v[1], v[2]});
  }
  if (!header_seen) throw ConfigError(fmt::format("{}:1:1: header: the file is empty", file));
  if (script.rows_.empty()) throw ConfigError(fmt::format("{}:{}:1: no command rows after the header", file, line_no));
  return script;
}

WheelCommand WheelCommandScript::CommandAt(double t_s) const {
  auto it = std::upper_bound(rows_.begin(), rows_.end(), t_s,
                             [](double t, const WheelCommand& c) { return t < c.t_s; });
  if (it == rows_.begin()) return {t_s, 0.0, 0.0};
  WheelCommand c = *(it - 1);
  c.t_s = t_s;
  return c;
}

}  // namespace lagr::tools
