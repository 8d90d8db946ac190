#include "tools/common/yaml_map.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace lagr {
namespace {

std::string MarkString(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return fmt::format("{}:{}:{}", file, mark.line + 1, mark.column + 1);
}

std::string ShortValue(const YAML::Node& n) {
  if (n.IsScalar()) return fmt::format("'{}'", n.Scalar());
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "null";
}

}  // namespace

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::ToString() const {
  if (std::isinf(lo) && std::isinf(hi)) return "any finite number";
  if (std::isinf(hi)) return fmt::format("{} {}", lo_open ? "greater than" : "at least", lo);
  if (std::isinf(lo)) return fmt::format("{} {}", hi_open ? "less than" : "at most", hi);
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
}

YamlMap YamlMap::LoadFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(fmt::format("{}: cannot open file", path));
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: YAML syntax error: {}", MarkString(path, e.mark), e.msg));
  }
  if (!root.IsMap()) throw ConfigError(fmt::format("{}: the top level must be a mapping", path));
  return YamlMap(root, path, "");
}

YamlMap YamlMap::LoadString(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: YAML syntax error: {}", MarkString(file, e.mark), e.msg));
  }
  if (!root.IsMap()) throw ConfigError(fmt::format("{}: the top level must be a mapping", file));
  return YamlMap(root, file, "");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {
  if (!node_.IsMap()) {
    throw ConfigError(fmt::format("{}: {}: expected a mapping, got {}", MarkString(file_, node_.Mark()),
                                  key_path_.empty() ? "<top level>" : key_path_, ShortValue(node_)));
  }
}

std::string YamlMap::KeyName(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

int YamlMap::line() const { return node_.Mark().is_null() ? 0 : node_.Mark().line + 1; }

std::string YamlMap::Location(const std::string& key) const {
  const YAML::Node& c = node_;
  if (!key.empty()) {
    for (auto it = c.begin(); it != c.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) return MarkString(file_, it->first.Mark());
    }
  }
  return MarkString(file_, node_.Mark());
}

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  throw ConfigError(fmt::format("{}: {}: {}", Location(key), KeyName(key), what));
}

void YamlMap::FailHere(const std::string& what) const {
  throw ConfigError(fmt::format("{}: {}: {}", MarkString(file_, node_.Mark()),
                                key_path_.empty() ? "<top level>" : key_path_, what));
}

bool YamlMap::Has(const std::string& key) const {
  const YAML::Node& c = node_;
  return static_cast<bool>(c[key]);
}

YAML::Node YamlMap::Lookup(const std::string& key) {
  if (std::find(read_keys_.begin(), read_keys_.end(), key) == read_keys_.end()) read_keys_.push_back(key);
  const YAML::Node& c = node_;
  return c[key];
}

double YamlMap::ToDouble(const std::string& key, const YAML::Node& n) const {
  if (!n.IsScalar()) Fail(key, fmt::format("expected a number, got {}", ShortValue(n)));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, fmt::format("expected a number, got {}", ShortValue(n)));
  }
  if (!std::isfinite(v)) Fail(key, fmt::format("expected a finite number, got {}", ShortValue(n)));
  return v;
}

double YamlMap::Get(const std::string& key, double default_value, Range range) {
  YAML::Node n = Lookup(key);
  if (!n) return default_value;
  double v = ToDouble(key, n);
  if (!range.Contains(v)) Fail(key, fmt::format("{} is out of range: must be {}", v, range.ToString()));
  return v;
}

double YamlMap::Require(const std::string& key, Range range) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  return Get(key, 0.0, range);
}

int YamlMap::GetInt(const std::string& key, int default_value, Range range) {
  YAML::Node n = Lookup(key);
  if (!n) return default_value;
  double v = ToDouble(key, n);
  if (v != std::floor(v) || std::abs(v) > 2e9) Fail(key, fmt::format("expected a whole number, got {}", ShortValue(n)));
  if (!range.Contains(v)) Fail(key, fmt::format("{} is out of range: must be {}", v, range.ToString()));
  return static_cast<int>(v);
}

int YamlMap::RequireInt(const std::string& key, Range range) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  return GetInt(key, 0, range);
}

bool YamlMap::GetBool(const std::string& key, bool default_value) {
  YAML::Node n = Lookup(key);
  if (!n) return default_value;
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  Fail(key, fmt::format("expected true or false, got {}", ShortValue(n)));
}

std::string YamlMap::GetString(const std::string& key, const std::string& default_value) {
  YAML::Node n = Lookup(key);
  if (!n) return default_value;
  if (!n.IsScalar()) Fail(key, fmt::format("expected a string, got {}", ShortValue(n)));
  return n.Scalar();
}

std::string YamlMap::RequireString(const std::string& key) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  return GetString(key, "");
}

std::string YamlMap::GetEnum(const std::string& key, const std::string& default_value,
                             const std::vector<std::string>& allowed) {
  std::string v = GetString(key, default_value);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    Fail(key, fmt::format("'{}' is not one of: {}", v, fmt::join(allowed, ", ")));
  }
  return v;
}

Eigen::Vector2d YamlMap::GetVector2(const std::string& key, const Eigen::Vector2d& default_value) {
  if (!Has(key)) {
    Lookup(key);
    return default_value;
  }
  return RequireVector2(key);
}

Eigen::Vector2d YamlMap::RequireVector2(const std::string& key) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  YAML::Node n = Lookup(key);
  if (!n.IsSequence() || n.size() != 2) Fail(key, fmt::format("expected [x, y], got {}", ShortValue(n)));
  return {ToDouble(key, n[0]), ToDouble(key, n[1])};
}

Eigen::Vector3d YamlMap::GetVector3(const std::string& key, const Eigen::Vector3d& default_value, Range each) {
  if (!Has(key)) {
    Lookup(key);
    return default_value;
  }
  return RequireVector3(key, each);
}

Eigen::Vector3d YamlMap::RequireVector3(const std::string& key, Range each) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  YAML::Node n = Lookup(key);
  if (!n.IsSequence() || n.size() != 3) Fail(key, fmt::format("expected a list of 3 numbers, got {}", ShortValue(n)));
  Eigen::Vector3d v(ToDouble(key, n[0]), ToDouble(key, n[1]), ToDouble(key, n[2]));
  for (int i = 0; i < 3; ++i) {
    if (!each.Contains(v[i])) Fail(key, fmt::format("element {} ({}) is out of range: must be {}", i, v[i], each.ToString()));
  }
  return v;
}

std::vector<Eigen::Vector2d> YamlMap::RequirePointList(const std::string& key, int min_points) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  YAML::Node n = Lookup(key);
  if (!n.IsSequence()) Fail(key, fmt::format("expected a list of [x, y] points, got {}", ShortValue(n)));
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    if (!p.IsSequence() || p.size() != 2) {
      Fail(key, fmt::format("point {} must be [x, y], got {}", i, ShortValue(p)));
    }
    points.emplace_back(ToDouble(key, p[0]), ToDouble(key, p[1]));
  }
  if (static_cast<int>(points.size()) < min_points) {
    Fail(key, fmt::format("needs at least {} points, got {}", min_points, points.size()));
  }
  return points;
}

YamlMap YamlMap::RequireMap(const std::string& key) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  YAML::Node n = Lookup(key);
  if (!n.IsMap()) Fail(key, fmt::format("expected a mapping, got {}", ShortValue(n)));
  return YamlMap(n, file_, KeyName(key));
}

std::optional<YamlMap> YamlMap::GetMap(const std::string& key) {
  if (!Has(key)) {
    Lookup(key);
    return std::nullopt;
  }
  return RequireMap(key);
}

std::vector<std::pair<YAML::Node, std::string>> YamlMap::ListItems(const std::string& key) {
  YAML::Node n = Lookup(key);
  std::vector<std::pair<YAML::Node, std::string>> items;
  if (!n) return items;
  if (!n.IsSequence()) Fail(key, fmt::format("expected a list, got {}", ShortValue(n)));
  for (std::size_t i = 0; i < n.size(); ++i) items.emplace_back(n[i], fmt::format("{}[{}]", KeyName(key), i));
  return items;
}

std::vector<YamlMap> YamlMap::GetMapList(const std::string& key) {
  std::vector<YamlMap> out;
  for (const auto& [item, name] : ListItems(key)) {
    if (!item.IsMap()) {
      throw ConfigError(fmt::format("{}: {}: expected a mapping, got {}", MarkString(file_, item.Mark()), name,
                                    ShortValue(item)));
    }
    out.emplace_back(item, file_, name);
  }
  return out;
}

bool YamlMap::IsMap(const std::string& key) const {
  const YAML::Node& c = node_;
  const YAML::Node n = c[key];
  return n && n.IsMap();
}

std::vector<YamlListItem> YamlMap::GetScalarOrMapList(const std::string& key) {
  std::vector<YamlListItem> out;
  for (const auto& [item, name] : ListItems(key)) {
    YamlListItem li;
    li.name = name;
    li.location = MarkString(file_, item.Mark());
    if (item.IsScalar()) {
      li.scalar = item.Scalar();
    } else if (item.IsMap()) {
      li.map.emplace(item, file_, li.name);
    } else {
      throw ConfigError(fmt::format("{}: {}: expected a string or a mapping, got {}", li.location, li.name,
                                    ShortValue(item)));
    }
    out.push_back(std::move(li));
  }
  return out;
}

std::vector<std::string> YamlMap::GetStringList(const std::string& key) {
  std::vector<std::string> out;
  for (const YamlListItem& item : GetScalarOrMapList(key)) {
    if (!item.scalar) throw ConfigError(fmt::format("{}: {}: expected a string, got a mapping", item.location, item.name));
    out.push_back(*item.scalar);
  }
  return out;
}

std::vector<int> YamlMap::GetIntList(const std::string& key, Range each) {
  std::vector<int> out;
  for (const YamlListItem& item : GetScalarOrMapList(key)) {
    const auto fail = [&](const std::string& what) {
      throw ConfigError(fmt::format("{}: {}: {}", item.location, item.name, what));
    };
    if (!item.scalar) fail("expected a whole number, got a mapping");
    double v = 0.0;
    try {
      v = YAML::Node(*item.scalar).as<double>();
    } catch (const YAML::Exception&) {
      fail(fmt::format("expected a whole number, got '{}'", *item.scalar));
    }
    if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 2e9) {
      fail(fmt::format("expected a whole number, got '{}'", *item.scalar));
    }
    if (!each.Contains(v)) fail(fmt::format("{} is out of range: must be {}", v, each.ToString()));
    out.push_back(static_cast<int>(v));
  }
  return out;
}

void YamlMap::Finish() const {
  const YAML::Node& c = node_;
  for (auto it = c.begin(); it != c.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(read_keys_.begin(), read_keys_.end(), k) == read_keys_.end()) {
      throw ConfigError(fmt::format("{}: {}: unknown key", MarkString(file_, it->first.Mark()), KeyName(k)));
    }
  }
}

void YamlMap::RejectUnknownKeys(const std::vector<std::string>& known) const {
  const YAML::Node& c = node_;
  for (auto it = c.begin(); it != c.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      throw ConfigError(fmt::format("{}: {}: unknown key (expected one of: {})", MarkString(file_, it->first.Mark()),
                                    KeyName(k), fmt::join(known, ", ")));
    }
  }
}

}  // namespace lagr
