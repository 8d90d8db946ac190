// Settings: each config struct declares each of its settings once, and that
// one declaration drives the strict YAML decoder, Validate() for structs built
// in code, and the documentation tables (`lagr settings`, docs/*.md).
//
// The default of a setting is its member initializer. A declaration, in the
// struct's .cc file (in the style of Drake's Serialize(Archive*)):
//
//   const Settings<ReplannerOptions>& ReplannerOptions::Declaration() {
//     static const Settings<ReplannerOptions> s = [] {
//       Settings<ReplannerOptions> s("planner.replanner", "when to plan");
//       s.Field("cycle_period_s", &ReplannerOptions::cycle_period_s, Range::Positive(), "s",
//               "re-validate the current path this often");
//       s.Rules([](const ReplannerOptions& o, const SettingsRules& r) {
//         r.Require(o.cycle_period_s <= o.replan_period_s, "...");
//       });
//       return s;
//     }();
//     return s;
//   }
//
// A declaration knows the dotted path of its section in its file ("" for the
// file's top level); a nested section is declared by its member alone and takes
// its key from the nested declaration's path. Errors:
//   - decoding: ConfigError "file:line:col: dotted.key: what", unknown keys too;
//   - Validate(): ConfigError "dotted.key: what", the same `what` as decoding;
//   - cross-field rules (code, one function per struct): ConfigError located at
//     the section, "file:line:col: section.path: what" when decoded (the file
//     alone for the top level), "section.path: what" from Validate().
// A section whose keys are shared by two declarations has one owner, which
// decodes it strictly; the other is a Part() (it reads only its own keys).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "tools/common/config_error.h"
#include "tools/common/yaml_map.h"

namespace lagr {

// A rule an integer setting follows beyond its range.
struct IntRule {
  std::string text;  // "odd", "a multiple of 16", "a power of two": "200 is not odd"
  std::function<bool(int64_t)> holds;

  static IntRule Odd();
  static IntRule MultipleOf(int64_t n);
  static IntRule PowerOfTwo();
};

// One row of a settings table: a key of a section with its unit, default,
// range and one line of documentation.
struct SettingRow {
  std::string key;  // relative to the table's section ("stereo_options.block_size" in a group)
  std::string unit;
  std::string default_text;
  std::string range_text;
  std::string doc;
};

// The settings of one section, for docs and `lagr settings`.
struct SettingsTable {
  std::string id;    // the section's dotted path; "path#part" for a Part()
  std::string path;  // the section's dotted path
  std::string doc;
  std::vector<SettingRow> rows;
};

// Cross-field rules report through this; the first broken rule throws a
// ConfigError located at the section.
class SettingsRules {
 public:
  explicit SettingsRules(std::string prefix) : prefix_(std::move(prefix)) {}
  void Require(bool ok, const std::string& what) const {
    if (!ok) Fail(what);
  }
  [[noreturn]] void Fail(const std::string& what) const { throw ConfigError(prefix_ + what); }

 private:
  std::string prefix_;  // "file:line:col: section.path: ", "section.path: " or ""
};

// The top-level sections of a settings file: the one place that knows them all.
struct FileSection {
  std::string name;
  std::string doc;  // what it holds and who decodes it
};

class SettingsFile {
 public:
  SettingsFile(std::string name, std::vector<FileSection> sections)
      : name_(std::move(name)), sections_(std::move(sections)) {}
  // Parses a file; a top-level key that is not one of the sections is an
  // error naming file, line and key.
  YamlMap Load(const std::string& path) const;
  YamlMap Parse(const std::string& text, const std::string& file) const;
  const std::string& name() const { return name_; }
  const std::vector<FileSection>& sections() const { return sections_; }

 private:
  std::string name_;
  std::vector<FileSection> sections_;
};

namespace settings_internal {

std::string JoinKey(const std::string& path, const std::string& key);
std::string RangeText(const Range& r);  // compact, for tables: "> 0", "[1, 50]"
std::string NumberText(double v);
std::string OutOfRange(double v, const Range& r);  // "2 is out of range: must be at most 1.3"
std::optional<std::string> CheckInt(int64_t v, const Range& r, const std::optional<IntRule>& rule);
std::optional<std::string> CheckVector3(const Eigen::Vector3d& v, const std::array<Range, 3>& r);
std::string Vector3Text(const Eigen::Vector3d& v);
std::string ChoicesText(const std::vector<std::string>& names);
[[noreturn]] void FailValidate(const std::string& path, const std::string& key, const std::string& what);
// The part of `path` below `parent` ("a.b.c" under "a" is "b.c"), or nullopt.
std::optional<std::string> RelativePath(const std::string& parent, const std::string& path);
int64_t DecodeInt64(YamlMap& map, const std::string& key, int64_t current);

}  // namespace settings_internal

// A declared number of a section, with access to its value (for tests that
// probe every range): `key` is relative to the section ("group.key" in a group).
template <class T>
struct NumericSetting {
  std::string key;
  Range range;
  bool integer = false;
  std::function<void(T&, double)> set;
};

namespace settings_internal {

// One declared setting of T (a field, a nested section, a list, ...).
template <class T>
class Setting {
 public:
  virtual ~Setting() = default;
  virtual void Decode(YamlMap& map, T& o) const = 0;  // `map` is the section's mapping
  virtual void Validate(const T& o, const std::string& path) const = 0;
  virtual void AddRows(const T& defaults, const std::string& prefix, std::vector<SettingRow>* rows) const = 0;
  virtual void AddTables(const T& /*defaults*/, std::vector<SettingsTable>* /*tables*/) const {}
  virtual void AddNumeric(const std::string& /*prefix*/, std::vector<NumericSetting<T>>* /*out*/) const {}
  // A field that must be given: throws naming the mapping when it is absent.
  virtual void CheckPresent(const YamlMap& /*map*/) const {}
  virtual bool MakeRequired() { return false; }  // false: not a named field
};

}  // namespace settings_internal

template <class T>
class Settings {
 public:
  using Rule = std::function<void(const T&, const SettingsRules&)>;

  // `path`: the section's dotted path in its file ("" for the top level);
  // `doc`: one line about the section.
  Settings(std::string path, std::string doc) : path_(std::move(path)), doc_(std::move(doc)) {}
  Settings(Settings&&) = default;

  // --- Declaring: each setting once. The default is the member's initializer.
  Settings& Field(std::string name, double T::*m, Range range, std::string unit, std::string doc) {
    return Add<NumberField>(std::move(name), std::move(unit), std::move(doc), m, range);
  }
  Settings& Field(std::string name, int T::*m, Range range, std::string unit, std::string doc,
                  std::optional<IntRule> rule = std::nullopt) {
    return Add<IntField<int>>(std::move(name), std::move(unit), std::move(doc), m, range, std::move(rule));
  }
  Settings& Field(std::string name, int64_t T::*m, Range range, std::string unit, std::string doc,
                  std::optional<IntRule> rule = std::nullopt) {
    return Add<IntField<int64_t>>(std::move(name), std::move(unit), std::move(doc), m, range, std::move(rule));
  }
  Settings& Field(std::string name, bool T::*m, std::string doc) {
    return Add<BoolField>(std::move(name), "", std::move(doc), m);
  }
  // Free text (a name).
  Settings& Field(std::string name, std::string T::*m, std::string doc) {
    return Add<TextField>(std::move(name), "", std::move(doc), m);
  }
  // [x, y, z], each element in its own range.
  Settings& Field(std::string name, Eigen::Vector3d T::*m, std::array<Range, 3> each, std::string unit,
                  std::string doc) {
    return Add<Vector3Field>(std::move(name), std::move(unit), std::move(doc), m, each);
  }
  // Absent from the file by default; `absent` says what that means.
  Settings& Field(std::string name, std::optional<double> T::*m, Range range, std::string unit, std::string doc,
                  std::string absent) {
    return Add<OptionalNumberField>(std::move(name), std::move(unit), std::move(doc), m, range, std::move(absent));
  }
  // The field declared last must be given (its table shows "required"), for a
  // setting no default stands for, such as what kind of thing an entry is.
  Settings& Required() {
    if (settings_.empty() || !settings_.back()->MakeRequired()) {
      throw std::logic_error(fmt::format("settings: Required() in '{}' follows no field", path_));
    }
    return *this;
  }
  // One of a list of names.
  Settings& Choice(std::string name, std::string T::*m, std::vector<std::string> choices, std::string doc) {
    return Add<TextChoiceField>(std::move(name), "", std::move(doc), m, std::move(choices));
  }
  // One of a list of names, each standing for a value of an enum.
  template <class E>
  Settings& Choice(std::string name, E T::*m, std::vector<std::pair<std::string, E>> choices, std::string doc) {
    return Add<EnumChoiceField<E>>(std::move(name), "", std::move(doc), m, std::move(choices));
  }
  // A nested section: the member's type declares it; its key is the part of its
  // path below this section's (it may be dotted, "sensors.ir", in a top-level part).
  template <class U>
  Settings& Section(U T::*m) {
    const Settings<U>& child = U::Declaration();
    const std::optional<std::string> rel = settings_internal::RelativePath(path_, child.path());
    if (!rel || rel->empty()) {
      throw std::logic_error(fmt::format("settings: section '{}' cannot hold '{}'", path_, child.path()));
    }
    settings_.push_back(std::make_unique<SectionSetting<U>>(*rel, m, &child));
    return *this;
  }
  // A list of sections, min_count to max_count of them; each entry starts from
  // U's defaults, the list's default is the member's initializer.
  template <class U>
  Settings& List(std::vector<U> T::*m, int min_count, int max_count, std::string doc) {
    const Settings<U>& child = U::Declaration();
    const std::optional<std::string> rel = settings_internal::RelativePath(path_, child.path());
    if (!rel || rel->empty() || rel->find('.') != std::string::npos) {
      throw std::logic_error(fmt::format("settings: section '{}' cannot hold the list '{}'", path_, child.path()));
    }
    settings_.push_back(std::make_unique<ListSetting<U>>(*rel, m, &child, min_count, max_count, std::move(doc)));
    return *this;
  }
  // A mapping `name` inside this section whose settings are members of T
  // itself; `declare` declares them. Its rows show in this section's table as
  // "name.key".
  Settings& Group(std::string name, std::string doc, const std::function<void(Settings<T>&)>& declare) {
    auto group = std::make_unique<Settings<T>>(settings_internal::JoinKey(path_, name), std::move(doc));
    declare(*group);
    settings_.push_back(std::make_unique<GroupSetting>(std::move(name), std::move(group)));
    return *this;
  }
  // T derives from B and B's settings are T's, in the same section (B is a
  // part of it: the robot's share of a section the simulator owns).
  template <class B>
  Settings& Include(const Settings<B>& base) {
    static_assert(std::is_base_of_v<B, T>);
    if (base.path() != path_) {
      throw std::logic_error(fmt::format("settings: '{}' cannot include '{}'", path_, base.path()));
    }
    settings_.push_back(std::make_unique<IncludeSetting<B>>(&base));
    for (const auto& rule : base.rules_) {
      rules_.push_back([rule](const T& o, const SettingsRules& r) { rule(static_cast<const B&>(o), r); });
    }
    return *this;
  }
  // This section also holds the keys of `other`, a Part() decoded into a
  // struct of its own by its owner: decoding this section checks them too.
  template <class U>
  Settings& Alongside(const Settings<U>& other) {
    if (other.path() != path_ || !other.part()) {
      throw std::logic_error(fmt::format("settings: '{}' cannot hold '{}' alongside", path_, other.path()));
    }
    settings_.push_back(std::make_unique<AlongsideSetting<U>>(&other));
    return *this;
  }
  // A key that was a setting: naming it is an error that says where it went.
  Settings& Retired(std::string name, std::string instead) {
    settings_.push_back(std::make_unique<RetiredSetting>(std::move(name), std::move(instead)));
    return *this;
  }
  // The cross-field rules of T.
  Settings& Rules(Rule rule) {
    rules_.push_back(std::move(rule));
    return *this;
  }
  // This declaration holds some of its section's keys; another owns the
  // section and rejects its unknown keys. `label` tells the two apart in docs.
  Settings& Part(std::string label) {
    part_ = std::move(label);
    return *this;
  }

  // --- Using.
  const std::string& path() const { return path_; }
  const std::string& doc() const { return doc_; }
  bool part() const { return !part_.empty(); }

  // Decodes T from its section under `parent` (a mapping on the section's
  // path: the file's root for any section). An absent section gives the defaults.
  T FromParent(YamlMap& parent) const {
    T o{};
    const std::optional<std::string> rel = settings_internal::RelativePath(parent.key_path(), path_);
    if (!rel) throw std::logic_error(fmt::format("settings: '{}' is not under '{}'", path_, parent.key_path()));
    DecodeUnder(parent, *rel, o);
    return o;
  }
  // Decodes T from its own section's mapping (the section's location in
  // errors of rules: the mapping's first key).
  T FromSection(YamlMap& section) const {
    T o{};
    DecodeSection(section, o, section.Location(""));
    return o;
  }
  // Range and rule checks of a struct built in code.
  void Validate(const T& o) const { ValidateAt(o, path_); }

  // This section's table (when it has rows), then its nested sections' tables.
  std::vector<SettingsTable> Tables() const {
    const T defaults{};
    std::vector<SettingsTable> tables;
    AddTablesOf(defaults, &tables);
    return tables;
  }

  // The numbers of T's own section (its groups' and included ones too, not
  // nested sections'), for tests that probe every range.
  std::vector<NumericSetting<T>> NumericSettings() const {
    std::vector<NumericSetting<T>> out;
    AddNumericOf("", &out);
    return out;
  }

  // --- Internal, used by nested declarations.
  void DecodeUnder(YamlMap& parent, const std::string& rel, T& o) const {
    if (rel.empty()) {
      DecodeSection(parent, o, parent.key_path().empty() ? parent.file() : parent.Location(""));
      return;
    }
    const size_t dot = rel.find('.');
    const std::string key = rel.substr(0, dot);
    if (!parent.Has(key)) return;  // absent: the defaults stand
    YamlMap sub = parent.RequireMap(key);
    if (dot == std::string::npos) {
      DecodeSection(sub, o, parent.Location(key));
    } else {
      DecodeUnder(sub, rel.substr(dot + 1), o);
    }
  }
  void DecodeSection(YamlMap& map, T& o, const std::string& location) const {
    DecodeFields(map, o, /*check_required=*/false);
    if (!part()) map.Finish();
    CheckRequired(map);
    CheckRules(o, map.key_path().empty() ? location + ": " : location + ": " + map.key_path() + ": ");
  }
  // check_required false: the caller checks them after the unknown keys, so
  // that a misspelt key is named as such, not as a missing one.
  void DecodeFields(YamlMap& map, T& o, bool check_required = true) const {
    for (const auto& s : settings_) s->Decode(map, o);
    if (check_required) CheckRequired(map);
  }
  void CheckRequired(const YamlMap& map) const {
    for (const auto& s : settings_) s->CheckPresent(map);
  }
  void ValidateAt(const T& o, const std::string& path) const {
    ValidateFields(o, path);
    CheckRules(o, path.empty() ? std::string() : path + ": ");
  }
  void ValidateFields(const T& o, const std::string& path) const {
    for (const auto& s : settings_) s->Validate(o, path);
  }
  void CheckRules(const T& o, const std::string& prefix) const {
    const SettingsRules r(prefix);
    for (const auto& rule : rules_) rule(o, r);
  }
  void AddRowsOf(const T& defaults, const std::string& prefix, std::vector<SettingRow>* rows) const {
    for (const auto& s : settings_) s->AddRows(defaults, prefix, rows);
  }
  void AddTablesOf(const T& defaults, std::vector<SettingsTable>* tables) const {
    SettingsTable t{part() ? path_ + "#" + part_ : path_, path_, doc_, {}};
    AddRowsOf(defaults, "", &t.rows);
    if (!t.rows.empty()) tables->push_back(std::move(t));
    AddNestedTablesOf(defaults, tables);
  }
  void AddNestedTablesOf(const T& defaults, std::vector<SettingsTable>* tables) const {
    for (const auto& s : settings_) s->AddTables(defaults, tables);
  }
  void AddNumericOf(const std::string& prefix, std::vector<NumericSetting<T>>* out) const {
    for (const auto& s : settings_) s->AddNumeric(prefix, out);
  }

 private:
  template <class U>
  friend class Settings;
  using Base = settings_internal::Setting<T>;

  template <class S, class... A>
  Settings& Add(A&&... args) {
    settings_.push_back(std::make_unique<S>(std::forward<A>(args)...));
    return *this;
  }

  // A named field of T.
  class Named : public Base {
   public:
    Named(std::string name, std::string unit, std::string doc)
        : name_(std::move(name)), unit_(std::move(unit)), doc_(std::move(doc)) {}
    void AddRows(const T& defaults, const std::string& prefix, std::vector<SettingRow>* rows) const override {
      rows->push_back({prefix + name_, unit_, required_ ? "required" : DefaultText(defaults), RangeText(), doc_});
    }
    void CheckPresent(const YamlMap& map) const override {
      if (required_ && !map.Has(name_)) map.FailHere(fmt::format("missing required key '{}'", name_));
    }
    bool MakeRequired() override { return required_ = true; }
    virtual std::string DefaultText(const T& defaults) const = 0;
    virtual std::string RangeText() const = 0;

   protected:
    std::string name_, unit_, doc_;
    bool required_ = false;
  };

  class NumberField : public Named {
   public:
    NumberField(std::string name, std::string unit, std::string doc, double T::*m, Range range)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m), range_(range) {}
    void Decode(YamlMap& map, T& o) const override {
      const double v = map.Get(this->name_, o.*m_, Range::Any());
      if (!range_.Contains(v)) map.Fail(this->name_, settings_internal::OutOfRange(v, range_));
      o.*m_ = v;
    }
    void Validate(const T& o, const std::string& path) const override {
      if (!range_.Contains(o.*m_)) {
        settings_internal::FailValidate(path, this->name_, settings_internal::OutOfRange(o.*m_, range_));
      }
    }
    std::string DefaultText(const T& d) const override { return settings_internal::NumberText(d.*m_); }
    std::string RangeText() const override { return settings_internal::RangeText(range_); }
    void AddNumeric(const std::string& prefix, std::vector<NumericSetting<T>>* out) const override {
      auto m = m_;
      out->push_back({prefix + this->name_, range_, false, [m](T& o, double v) { o.*m = v; }});
    }

   private:
    double T::*m_;
    Range range_;
  };

  template <class I>
  class IntField : public Named {
   public:
    IntField(std::string name, std::string unit, std::string doc, I T::*m, Range range, std::optional<IntRule> rule)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m), range_(range), rule_(std::move(rule)) {}
    void Decode(YamlMap& map, T& o) const override {
      I v;
      if constexpr (std::is_same_v<I, int>) {
        v = map.GetInt(this->name_, o.*m_, Range::Any());
      } else {
        v = settings_internal::DecodeInt64(map, this->name_, o.*m_);
      }
      if (auto what = settings_internal::CheckInt(v, range_, rule_)) map.Fail(this->name_, *what);
      o.*m_ = v;
    }
    void Validate(const T& o, const std::string& path) const override {
      if (auto what = settings_internal::CheckInt(o.*m_, range_, rule_)) {
        settings_internal::FailValidate(path, this->name_, *what);
      }
    }
    std::string DefaultText(const T& d) const override { return fmt::format("{}", d.*m_); }
    std::string RangeText() const override {
      const std::string r = settings_internal::RangeText(range_);
      return rule_ ? r + ", " + rule_->text : r;
    }
    void AddNumeric(const std::string& prefix, std::vector<NumericSetting<T>>* out) const override {
      auto m = m_;
      out->push_back({prefix + this->name_, range_, true, [m](T& o, double v) { o.*m = static_cast<I>(v); }});
    }

   private:
    I T::*m_;
    Range range_;
    std::optional<IntRule> rule_;
  };

  class BoolField : public Named {
   public:
    BoolField(std::string name, std::string unit, std::string doc, bool T::*m)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m) {}
    void Decode(YamlMap& map, T& o) const override { o.*m_ = map.GetBool(this->name_, o.*m_); }
    void Validate(const T&, const std::string&) const override {}
    std::string DefaultText(const T& d) const override { return d.*m_ ? "true" : "false"; }
    std::string RangeText() const override { return "true, false"; }

   private:
    bool T::*m_;
  };

  class TextField : public Named {
   public:
    TextField(std::string name, std::string unit, std::string doc, std::string T::*m)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m) {}
    void Decode(YamlMap& map, T& o) const override { o.*m_ = map.GetString(this->name_, o.*m_); }
    void Validate(const T&, const std::string&) const override {}
    std::string DefaultText(const T& d) const override { return (d.*m_).empty() ? "\"\"" : d.*m_; }
    std::string RangeText() const override { return "any text"; }

   private:
    std::string T::*m_;
  };

  class Vector3Field : public Named {
   public:
    Vector3Field(std::string name, std::string unit, std::string doc, Eigen::Vector3d T::*m, std::array<Range, 3> each)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m), each_(each) {}
    void Decode(YamlMap& map, T& o) const override {
      const Eigen::Vector3d v = map.GetVector3(this->name_, o.*m_, Range::Any());
      if (auto what = settings_internal::CheckVector3(v, each_)) map.Fail(this->name_, *what);
      o.*m_ = v;
    }
    void Validate(const T& o, const std::string& path) const override {
      if (auto what = settings_internal::CheckVector3(o.*m_, each_)) {
        settings_internal::FailValidate(path, this->name_, *what);
      }
    }
    std::string DefaultText(const T& d) const override { return settings_internal::Vector3Text(d.*m_); }
    std::string RangeText() const override {
      return fmt::format("x {}, y {}, z {}", settings_internal::RangeText(each_[0]),
                         settings_internal::RangeText(each_[1]), settings_internal::RangeText(each_[2]));
    }

   private:
    Eigen::Vector3d T::*m_;
    std::array<Range, 3> each_;
  };

  class OptionalNumberField : public Named {
   public:
    OptionalNumberField(std::string name, std::string unit, std::string doc, std::optional<double> T::*m, Range range,
                        std::string absent)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m), range_(range), absent_(std::move(absent)) {}
    void Decode(YamlMap& map, T& o) const override {
      if (!map.Has(this->name_)) return;
      const double v = map.Get(this->name_, 0.0, Range::Any());
      if (!range_.Contains(v)) map.Fail(this->name_, settings_internal::OutOfRange(v, range_));
      o.*m_ = v;
    }
    void Validate(const T& o, const std::string& path) const override {
      if ((o.*m_).has_value() && !range_.Contains(*(o.*m_))) {
        settings_internal::FailValidate(path, this->name_, settings_internal::OutOfRange(*(o.*m_), range_));
      }
    }
    std::string DefaultText(const T& d) const override {
      return (d.*m_).has_value() ? settings_internal::NumberText(*(d.*m_)) : absent_;
    }
    std::string RangeText() const override { return settings_internal::RangeText(range_); }

   private:
    std::optional<double> T::*m_;
    Range range_;
    std::string absent_;
  };

  class TextChoiceField : public Named {
   public:
    TextChoiceField(std::string name, std::string unit, std::string doc, std::string T::*m,
                    std::vector<std::string> choices)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m), choices_(std::move(choices)) {}
    void Decode(YamlMap& map, T& o) const override { o.*m_ = map.GetEnum(this->name_, o.*m_, choices_); }
    void Validate(const T& o, const std::string& path) const override {
      if (std::find(choices_.begin(), choices_.end(), o.*m_) == choices_.end()) {
        settings_internal::FailValidate(path, this->name_,
                                        fmt::format("'{}' is not one of: {}", o.*m_, fmt::join(choices_, ", ")));
      }
    }
    std::string DefaultText(const T& d) const override { return "`" + d.*m_ + "`"; }
    std::string RangeText() const override { return settings_internal::ChoicesText(choices_); }

   private:
    std::string T::*m_;
    std::vector<std::string> choices_;
  };

  template <class E>
  class EnumChoiceField : public Named {
   public:
    EnumChoiceField(std::string name, std::string unit, std::string doc, E T::*m,
                    std::vector<std::pair<std::string, E>> choices)
        : Named(std::move(name), std::move(unit), std::move(doc)), m_(m), choices_(std::move(choices)) {}
    void Decode(YamlMap& map, T& o) const override {
      const std::string v = map.GetEnum(this->name_, NameOf(o.*m_), Names());
      for (const auto& [n, e] : choices_) {
        if (n == v) o.*m_ = e;
      }
    }
    void Validate(const T& o, const std::string& path) const override {
      if (NameOf(o.*m_).empty()) {
        settings_internal::FailValidate(
            path, this->name_,
            fmt::format("{} is not one of: {}", static_cast<int64_t>(o.*m_), fmt::join(Names(), ", ")));
      }
    }
    std::string DefaultText(const T& d) const override { return fmt::format("`{}`", NameOf(d.*m_)); }
    std::string RangeText() const override { return settings_internal::ChoicesText(Names()); }

   private:
    std::string NameOf(E e) const {
      for (const auto& [n, v] : choices_) {
        if (v == e) return n;
      }
      return "";
    }
    std::vector<std::string> Names() const {
      std::vector<std::string> names;
      for (const auto& c : choices_) names.push_back(c.first);
      return names;
    }
    E T::*m_;
    std::vector<std::pair<std::string, E>> choices_;
  };

  template <class U>
  class SectionSetting : public Base {
   public:
    SectionSetting(std::string rel, U T::*m, const Settings<U>* child) : rel_(std::move(rel)), m_(m), child_(child) {}
    void Decode(YamlMap& map, T& o) const override { child_->DecodeUnder(map, rel_, o.*m_); }
    void Validate(const T& o, const std::string& path) const override {
      child_->ValidateAt(o.*m_, settings_internal::JoinKey(path, rel_));
    }
    void AddRows(const T&, const std::string&, std::vector<SettingRow>*) const override {}
    void AddTables(const T& defaults, std::vector<SettingsTable>* tables) const override {
      child_->AddTablesOf(defaults.*m_, tables);
    }

   private:
    std::string rel_;
    U T::*m_;
    const Settings<U>* child_;
  };

  template <class U>
  class ListSetting : public Base {
   public:
    ListSetting(std::string name, std::vector<U> T::*m, const Settings<U>* child, int min_count, int max_count,
                std::string doc)
        : name_(std::move(name)), m_(m), child_(child), min_(min_count), max_(max_count), doc_(std::move(doc)) {}
    void Decode(YamlMap& map, T& o) const override {
      if (!map.Has(name_)) return;
      std::vector<YamlMap> items = map.GetMapList(name_);
      if (auto what = CountError(items.size())) map.Fail(name_, *what);
      std::vector<U> list;
      for (YamlMap& item : items) {
        U u{};
        child_->DecodeSection(item, u, item.Location(""));
        list.push_back(std::move(u));
      }
      o.*m_ = std::move(list);
    }
    void Validate(const T& o, const std::string& path) const override {
      const std::vector<U>& list = o.*m_;
      if (auto what = CountError(list.size())) settings_internal::FailValidate(path, name_, *what);
      for (size_t i = 0; i < list.size(); ++i) {
        child_->ValidateAt(list[i], fmt::format("{}[{}]", settings_internal::JoinKey(path, name_), i));
      }
    }
    void AddRows(const T& defaults, const std::string& prefix, std::vector<SettingRow>* rows) const override {
      rows->push_back({prefix + name_, "", fmt::format("{} entries", (defaults.*m_).size()),
                       fmt::format("{} to {} entries", min_, max_), doc_});
    }
    void AddTables(const T&, std::vector<SettingsTable>* tables) const override {
      const U entry{};
      SettingsTable t{child_->path() + "[]", child_->path() + "[]", child_->doc(), {}};
      child_->AddRowsOf(entry, "", &t.rows);
      tables->push_back(std::move(t));
      child_->AddNestedTablesOf(entry, tables);
    }

   private:
    std::optional<std::string> CountError(size_t n) const {
      if (static_cast<int>(n) >= min_ && static_cast<int>(n) <= max_) return std::nullopt;
      return fmt::format("expected {} to {} entries, got {}", min_, max_, n);
    }
    std::string name_;
    std::vector<U> T::*m_;
    const Settings<U>* child_;
    int min_, max_;
    std::string doc_;
  };

  class GroupSetting : public Base {
   public:
    GroupSetting(std::string name, std::unique_ptr<Settings<T>> group) : name_(std::move(name)), group_(std::move(group)) {}
    void Decode(YamlMap& map, T& o) const override {
      if (!map.Has(name_)) return;
      YamlMap sub = map.RequireMap(name_);
      group_->DecodeSection(sub, o, map.Location(name_));
    }
    void Validate(const T& o, const std::string& path) const override {
      group_->ValidateAt(o, settings_internal::JoinKey(path, name_));
    }
    void AddRows(const T& defaults, const std::string& prefix, std::vector<SettingRow>* rows) const override {
      group_->AddRowsOf(defaults, prefix + name_ + ".", rows);
    }
    void AddTables(const T& defaults, std::vector<SettingsTable>* tables) const override {
      group_->AddNestedTablesOf(defaults, tables);
    }
    void AddNumeric(const std::string& prefix, std::vector<NumericSetting<T>>* out) const override {
      group_->AddNumericOf(prefix + name_ + ".", out);
    }

   private:
    std::string name_;
    std::unique_ptr<Settings<T>> group_;
  };

  template <class B>
  class IncludeSetting : public Base {
   public:
    explicit IncludeSetting(const Settings<B>* base) : base_(base) {}
    void Decode(YamlMap& map, T& o) const override { base_->DecodeFields(map, static_cast<B&>(o)); }
    void Validate(const T& o, const std::string& path) const override {
      base_->ValidateFields(static_cast<const B&>(o), path);
    }
    void AddRows(const T& defaults, const std::string& prefix, std::vector<SettingRow>* rows) const override {
      base_->AddRowsOf(static_cast<const B&>(defaults), prefix, rows);
    }
    void AddTables(const T& defaults, std::vector<SettingsTable>* tables) const override {
      base_->AddNestedTablesOf(static_cast<const B&>(defaults), tables);
    }
    void AddNumeric(const std::string& prefix, std::vector<NumericSetting<T>>* out) const override {
      std::vector<NumericSetting<B>> base;
      base_->AddNumericOf(prefix, &base);
      for (auto& n : base) {
        auto set = n.set;
        out->push_back({n.key, n.range, n.integer, [set](T& o, double v) { set(static_cast<B&>(o), v); }});
      }
    }

   private:
    const Settings<B>* base_;
  };

  template <class U>
  class AlongsideSetting : public Base {
   public:
    explicit AlongsideSetting(const Settings<U>* other) : other_(other) {}
    void Decode(YamlMap& map, T&) const override {
      U scratch{};
      other_->DecodeFields(map, scratch);
      other_->CheckRules(scratch, map.Location("") + ": " + map.key_path() + ": ");
    }
    void Validate(const T&, const std::string&) const override {}
    void AddRows(const T&, const std::string&, std::vector<SettingRow>*) const override {}

   private:
    const Settings<U>* other_;
  };

  class RetiredSetting : public Base {
   public:
    RetiredSetting(std::string name, std::string instead) : name_(std::move(name)), instead_(std::move(instead)) {}
    void Decode(YamlMap& map, T&) const override {
      if (map.Has(name_)) map.Fail(name_, "no longer a setting: " + instead_);
    }
    void Validate(const T&, const std::string&) const override {}
    void AddRows(const T&, const std::string&, std::vector<SettingRow>*) const override {}

   private:
    std::string name_, instead_;
  };

  std::string path_;
  std::string doc_;
  std::string part_;
  std::vector<std::unique_ptr<Base>> settings_;
  std::vector<Rule> rules_;
};

}  // namespace lagr
