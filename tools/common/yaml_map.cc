#include "tools/common/yaml_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"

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

std::string TooLarge(const std::string& file, std::uintmax_t size) {
  return fmt::format("{}: {} bytes is too large: a YAML input may have at most {} bytes (4 MiB)", file, size,
                     YamlMap::kMaxFileBytes);
}

// The length of the UTF-8 sequence starting at text[i], or 0 if none starts
// there (overlong forms, surrogates and code points past U+10FFFF included).
std::size_t Utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned b0 = byte(i);
  const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
    return byte(k) >= lo && byte(k) <= hi;
  };
  if (b0 < 0x80) return 1;
  if (b0 >= 0xC2 && b0 <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
    return cont(i + 1, lo, hi) && cont(i + 2) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
    return cont(i + 1, lo, hi) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  }
  return 0;
}

// YAML is Unicode text; lagr reads it as UTF-8 without control characters
// other than tab, line feed and carriage return. A binary file (a PNG, a log,
// a memory file given by mistake) fails here, at its first such byte, rather
// than as whatever the parser makes of it.
void CheckText(std::string_view text, const std::string& file) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = Utf8SequenceLength(text, i);
    const bool control = n == 1 && ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F);
    if (n == 0 || control) {
      throw ConfigError(fmt::format("{}:{}:{}: not a YAML text file: byte 0x{:02x} is {}", file, line, column, c,
                                    n == 0 ? "not UTF-8" : "a control character"));
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

// Walks every mapping of a document, nested ones and those in lists, and
// rejects a key given twice (yaml-cpp keeps both pairs; a lookup would take
// one without a word) and a key that is not a string. An alias is the node it
// names, so a document can hold one node many times or even inside itself:
// each container is walked once, known by where it starts and its type.
class KeyChecker {
 public:
  explicit KeyChecker(const std::string& file) : file_(file) {}

  // The dotted path of a node, built only for a message.
  struct Step {
    const Step* parent;
    const std::string* key;  // a mapping's key, or nullptr for a list item
    std::size_t index;
  };

  void Walk(const YAML::Node& node, const Step* at) {
    if (!node.IsMap() && !node.IsSequence()) return;
    const YAML::Mark mark = node.Mark();
    const uint64_t id =
        (static_cast<uint64_t>(static_cast<uint32_t>(mark.pos)) << 3) | static_cast<uint64_t>(node.Type());
    if (!walked_.insert(id).second) return;
    if (node.IsSequence()) {
      std::size_t index = 0;
      for (const YAML::Node& item : node) {
        const Step step{at, nullptr, index++};
        Walk(item, &step);
      }
      return;
    }
    std::unordered_map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      // A copy: the iterator hands out its pair as a temporary.
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        throw ConfigError(fmt::format("{}: {}: a key must be a string, got {}", MarkString(file_, key.Mark()),
                                      at == nullptr ? "<top level>" : Path(at), ShortValue(key)));
      }
      const auto [first, fresh] = seen.emplace(key.Scalar(), key.Mark());
      const Step step{at, &first->first, 0};
      if (!fresh) {
        throw ConfigError(fmt::format("{}: {}: key given twice (first at line {}, column {})",
                                      MarkString(file_, key.Mark()), Path(&step), first->second.line + 1,
                                      first->second.column + 1));
      }
      Walk(it->second, &step);
    }
  }

 private:
  static std::string Path(const Step* step) {
    if (step == nullptr) return "";
    const std::string parent = Path(step->parent);
    if (step->key == nullptr) return fmt::format("{}[{}]", parent, step->index);
    return parent.empty() ? *step->key : parent + "." + *step->key;
  }

  const std::string& file_;
  std::unordered_set<uint64_t> walked_;
};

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
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw ConfigError(fmt::format("{}: is a directory, not a YAML file", path));
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw ConfigError(fmt::format("{}: not a regular file, not a YAML file", path));
  }
  if (fs::is_regular_file(status)) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxFileBytes) throw ConfigError(TooLarge(path, size));
  }
  return LoadString(ReadFileToString(path), path);
}

YamlMap YamlMap::LoadString(const std::string& text, const std::string& file) {
  if (text.size() > kMaxFileBytes) throw ConfigError(TooLarge(file, text.size()));
  if (text.empty()) throw ConfigError(fmt::format("{}: the file is empty (expected a YAML mapping)", file));
  CheckText(text, file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: YAML syntax error: {}", MarkString(file, e.mark), e.msg));
  }
  if (!root.IsMap()) throw ConfigError(fmt::format("{}: the top level must be a mapping", file));
  KeyChecker{file}.Walk(root, nullptr);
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

std::vector<Eigen::Vector2d> YamlMap::RequirePointList(const std::string& key, int min_points, int max_points) {
  if (!Has(key)) FailHere(fmt::format("missing required key '{}'", key));
  YAML::Node n = Lookup(key);
  if (!n.IsSequence()) Fail(key, fmt::format("expected a list of [x, y] points, got {}", ShortValue(n)));
  if (n.size() > static_cast<std::size_t>(max_points)) {
    Fail(key, fmt::format("{} points are too many: at most {} are allowed", n.size(), max_points));
  }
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

std::vector<YamlMap> YamlMap::GetMapList(const std::string& key, int max_items) {
  std::vector<YamlMap> out;
  const std::vector<std::pair<YAML::Node, std::string>> items = ListItems(key);
  if (items.size() > static_cast<std::size_t>(max_items)) {
    Fail(key, fmt::format("{} entries are too many: at most {} are allowed", items.size(), max_items));
  }
  for (const auto& [item, name] : items) {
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
