#include "tools/common/settings.h"

#include <cmath>

namespace lagr {

IntRule IntRule::Odd() {
  return {"odd", [](int64_t v) { return v % 2 != 0; }};
}

IntRule IntRule::MultipleOf(int64_t n) {
  return {fmt::format("a multiple of {}", n), [n](int64_t v) { return v % n == 0; }};
}

IntRule IntRule::PowerOfTwo() {
  return {"a power of two", [](int64_t v) { return v > 0 && (v & (v - 1)) == 0; }};
}

YamlMap SettingsFile::Load(const std::string& path) const {
  YamlMap root = YamlMap::LoadFile(path);
  std::vector<std::string> names;
  for (const FileSection& s : sections_) names.push_back(s.name);
  root.RejectUnknownKeys(names);
  return root;
}

YamlMap SettingsFile::Parse(const std::string& text, const std::string& file) const {
  YamlMap root = YamlMap::LoadString(text, file);
  std::vector<std::string> names;
  for (const FileSection& s : sections_) names.push_back(s.name);
  root.RejectUnknownKeys(names);
  return root;
}

namespace settings_internal {

std::string JoinKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string NumberText(double v) { return fmt::format("{}", v); }

std::string RangeText(const Range& r) {
  const bool no_lo = std::isinf(r.lo), no_hi = std::isinf(r.hi);
  if (no_lo && no_hi) return "any";
  if (no_hi) return fmt::format("{} {}", r.lo_open ? ">" : "≥", r.lo);
  if (no_lo) return fmt::format("{} {}", r.hi_open ? "<" : "≤", r.hi);
  return fmt::format("{}{}, {}{}", r.lo_open ? "(" : "[", r.lo, r.hi, r.hi_open ? ")" : "]");
}

std::string OutOfRange(double v, const Range& r) {
  return fmt::format("{} is out of range: must be {}", v, r.ToString());
}

std::optional<std::string> CheckInt(int64_t v, const Range& r, const std::optional<IntRule>& rule) {
  if (!r.Contains(static_cast<double>(v))) return OutOfRange(static_cast<double>(v), r);
  if (rule && !rule->holds(v)) return fmt::format("{} is not {}", v, rule->text);
  return std::nullopt;
}

std::optional<std::string> CheckVector3(const Eigen::Vector3d& v, const std::array<Range, 3>& r) {
  for (int i = 0; i < 3; ++i) {
    if (!r[i].Contains(v[i])) {
      return fmt::format("element {} ({}) is out of range: must be {}", i, v[i], r[i].ToString());
    }
  }
  return std::nullopt;
}

std::string Vector3Text(const Eigen::Vector3d& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

std::string ChoicesText(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "`" : ", `") + n + "`";
  return out;
}

void FailValidate(const std::string& path, const std::string& key, const std::string& what) {
  throw ConfigError(fmt::format("{}: {}", JoinKey(path, key), what));
}

std::optional<std::string> RelativePath(const std::string& parent, const std::string& path) {
  if (parent.empty()) return path;
  if (path == parent) return std::string();
  if (path.size() > parent.size() && path.compare(0, parent.size(), parent) == 0 && path[parent.size()] == '.') {
    return path.substr(parent.size() + 1);
  }
  return std::nullopt;
}

int64_t DecodeInt64(YamlMap& map, const std::string& key, int64_t current) {
  if (!map.Has(key)) return current;
  const double v = map.Get(key, 0.0, Range::Any());
  if (v != std::floor(v) || std::abs(v) > 9e15) map.Fail(key, fmt::format("expected a whole number, got {}", v));
  return static_cast<int64_t>(v);
}

}  // namespace settings_internal
}  // namespace lagr
