// YamlMap: strict decoding of a YAML mapping into a plain config struct.
//
// Every read names its key; Finish() rejects keys nobody read (typos are errors,
// not silently ignored defaults). Every failure throws ConfigError with
// "file:line:column: dotted.key: what is wrong". Loading rejects, before any
// key is read, what no reader could see afterwards: a key given twice in any
// mapping of the document (yaml-cpp keeps both and a lookup silently takes one),
// a key that is not a string, a file larger than kMaxFileBytes, and text that is
// not UTF-8 (a binary file). Typical use (Drake-style config struct, then
// Validate()):
//
//   YamlMap m = YamlMap::LoadFile(path);
//   Options o;
//   o.period_s = m.Get("period_s", o.period_s, Range::Positive());
//   m.Finish();
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "tools/common/config_error.h"

namespace lagr {

// A closed or open numeric interval for range checks, printed in errors.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range LeftOpen(double lo, double hi) { return {lo, hi, true, false}; }
  bool Contains(double v) const;
  std::string ToString() const;
};

struct YamlListItem;

class YamlMap {
 public:
  // The largest YAML input lagr reads (docs/worlds.md "Limits"), checked before
  // parsing: 4 MiB, room for ten polygons of the largest allowed size written
  // with every digit, and about two seconds of yaml-cpp's parsing at worst.
  static constexpr std::size_t kMaxFileBytes = std::size_t{4} << 20;

  // Parses a file; a missing, unreadable or oversized file, a directory, a file
  // that is not UTF-8 text, a syntax error, a duplicated key or a top level that
  // is not a mapping throws, naming the file.
  static YamlMap LoadFile(const std::string& path);
  // Parses text (for tests and embedded defaults); `file` names it in errors.
  // The same checks as LoadFile, from the size on.
  static YamlMap LoadString(const std::string& text, const std::string& file);

  // `node` must be a mapping; `key_path` is its dotted path ("" for the root).
  // The checks for duplicated keys are LoadFile's and LoadString's: a node from
  // elsewhere has not had them.
  YamlMap(YAML::Node node, std::string file, std::string key_path);

  bool Has(const std::string& key) const;

  // Scalars: absent -> default; present but wrong type or out of range -> throws.
  double Get(const std::string& key, double default_value, Range range = Range::Any());
  int GetInt(const std::string& key, int default_value, Range range = Range::Any());
  bool GetBool(const std::string& key, bool default_value);
  std::string GetString(const std::string& key, const std::string& default_value);
  // One of `allowed`; the error lists them.
  std::string GetEnum(const std::string& key, const std::string& default_value,
                      const std::vector<std::string>& allowed);

  // Required scalars.
  double Require(const std::string& key, Range range = Range::Any());
  int RequireInt(const std::string& key, Range range = Range::Any());
  std::string RequireString(const std::string& key);

  // Fixed-size numeric lists: [x, y] and [x, y, z].
  Eigen::Vector2d GetVector2(const std::string& key, const Eigen::Vector2d& default_value);
  Eigen::Vector2d RequireVector2(const std::string& key);
  Eigen::Vector3d GetVector3(const std::string& key, const Eigen::Vector3d& default_value,
                             Range each = Range::Any());
  Eigen::Vector3d RequireVector3(const std::string& key, Range each = Range::Any());
  // A list of [x, y] points (polygons, paths); a list longer than max_points
  // throws before any point is decoded.
  std::vector<Eigen::Vector2d> RequirePointList(const std::string& key, int min_points,
                                                int max_points = std::numeric_limits<int>::max());

  // Nested mappings and lists of mappings.
  YamlMap RequireMap(const std::string& key);
  std::optional<YamlMap> GetMap(const std::string& key);
  // Absent -> empty; more than max_items entries throws before any is wrapped.
  std::vector<YamlMap> GetMapList(const std::string& key, int max_items = std::numeric_limits<int>::max());
  // Present and a mapping (to choose between two spellings of one key, e.g.
  // "seeds: [1, 2]" and "seeds: {from: 1, to: 8}"); reads nothing.
  bool IsMap(const std::string& key) const;

  // Lists of scalars: absent -> empty; a scalar where a list belongs, or an
  // item of the wrong type, throws naming the item ("modes[2]").
  std::vector<std::string> GetStringList(const std::string& key);
  std::vector<int> GetIntList(const std::string& key, Range each = Range::Any());
  // A list whose items are strings or mappings ("modes: [learn, {name: x, seeds: [1]}]").
  std::vector<YamlListItem> GetScalarOrMapList(const std::string& key);

  // Throws if the mapping has keys that were never read.
  void Finish() const;
  // Throws at the first key not in `known`, listing them: call it before
  // reading, so that a misspelt required key is reported as the typo it is
  // rather than as a missing key.
  void RejectUnknownKeys(const std::vector<std::string>& known) const;

  // Throws ConfigError located at `key` (or at this mapping when key is absent).
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void FailHere(const std::string& what) const;

  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  std::string KeyName(const std::string& key) const;  // dotted full name
  // "file:line:col" of the key's value, or of this mapping.
  std::string Location(const std::string& key) const;
  int line() const;  // 1-based line of this mapping

 private:
  YAML::Node Lookup(const std::string& key);
  // The items of the list at `key`, each with its name ("key[2]"); absent: none.
  std::vector<std::pair<YAML::Node, std::string>> ListItems(const std::string& key);
  double ToDouble(const std::string& key, const YAML::Node& n) const;

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::vector<std::string> read_keys_;
};

// An item of YamlMap::GetScalarOrMapList: exactly one of `scalar` and `map` is set.
struct YamlListItem {
  std::optional<std::string> scalar;
  std::optional<YamlMap> map;
  std::string name;      // "modes[3]"
  std::string location;  // "file:line:col"
};

}  // namespace lagr
