// The settings facility (tools/common/settings.h): one declaration per struct
// drives the strict decoder, Validate() and the tables; decoded and code-built
// values are rejected with the same words; rules are located at their section.
#include "tools/common/settings.h"

#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/settings_docs.h"

namespace lagr {
namespace {

using ::testing::HasSubstr;

enum class Mode { kFast, kCareful };

struct Inner {
  double gain = 1.0;
  int count = 3;
  static const Settings<Inner>& Declaration();
};

struct Entry {
  std::string name;
  Eigen::Vector3d position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  static const Settings<Entry>& Declaration();
};

struct Outer {
  double period_s = 0.5;
  int window_px = 5;
  int64_t budget = 3'000'000;
  bool enabled = true;
  std::string heuristic = "grid";
  Mode mode = Mode::kFast;
  std::optional<double> cap_mps;
  double lo = 0.0;
  double hi = 1.0;
  Inner inner;
  std::vector<Entry> entries = {Entry{"a"}, Entry{"b"}};
  static const Settings<Outer>& Declaration();
};

const Settings<Inner>& Inner::Declaration() {
  static const Settings<Inner> s = [] {
    Settings<Inner> s("outer.inner", "an inner section");
    s.Field("gain", &Inner::gain, Range::Positive(), "", "a gain");
    s.Field("count", &Inner::count, Range::Closed(1, 10), "", "a count");
    return s;
  }();
  return s;
}

const Settings<Entry>& Entry::Declaration() {
  static const Settings<Entry> s = [] {
    Settings<Entry> s("outer.entries", "one entry");
    s.Field("name", &Entry::name, "its name").Required();
    s.Field("position_m", &Entry::position_m, {Range::Any(), Range::Any(), Range::LeftOpen(0, 5)}, "m", "where");
    return s;
  }();
  return s;
}

const Settings<Outer>& Outer::Declaration() {
  static const Settings<Outer> s = [] {
    Settings<Outer> s("outer", "the outer section");
    s.Field("period_s", &Outer::period_s, Range::LeftOpen(0, 10), "s", "a period");
    s.Field("window_px", &Outer::window_px, Range::Closed(3, 99), "px", "a window", IntRule::Odd());
    s.Field("budget", &Outer::budget, Range::Positive(), "", "a budget");
    s.Field("enabled", &Outer::enabled, "a switch");
    s.Choice("heuristic", &Outer::heuristic, {"grid", "euclidean"}, "a heuristic");
    s.Choice("mode", &Outer::mode, {{"fast", Mode::kFast}, {"careful", Mode::kCareful}}, "a mode");
    s.Field("cap_mps", &Outer::cap_mps, Range::Positive(), "m/s", "a cap", "none");
    s.Group("limits", "the limits", [](Settings<Outer>& g) {
      g.Field("lo", &Outer::lo, Range::Closed(0, 1), "", "low");
      g.Field("hi", &Outer::hi, Range::Closed(0, 1), "", "high; at least `lo`");
    });
    s.Section(&Outer::inner);
    s.List(&Outer::entries, 1, 3, "the entries");
    s.Retired("old_key", "it is `period_s` now");
    s.Rules([](const Outer& o, const SettingsRules& r) {
      r.Require(o.lo <= o.hi, fmt::format("limits.lo ({}) must not exceed limits.hi ({})", o.lo, o.hi));
    });
    return s;
  }();
  return s;
}

// Decodes `outer:` of a YAML text.
Outer Decode(const std::string& yaml) {
  YamlMap root = YamlMap::LoadString(yaml, "t.yaml");
  Outer o = Outer::Declaration().FromParent(root);
  root.Finish();
  return o;
}

std::string DecodeError(const std::string& yaml) {
  try {
    Decode(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string ValidateError(const Outer& o) {
  try {
    Outer::Declaration().Validate(o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SettingsTest, DecodesEveryKindAndKeepsDefaultsOfAbsentKeys) {
  const Outer o = Decode(
      "outer:\n"
      "  period_s: 2.5\n"
      "  window_px: 7\n"
      "  budget: 12\n"
      "  enabled: false\n"
      "  heuristic: euclidean\n"
      "  mode: careful\n"
      "  cap_mps: 0.8\n"
      "  limits: {lo: 0.2}\n"
      "  inner: {count: 4}\n"
      "  entries:\n"
      "    - {name: x, position_m: [1, 2, 3]}\n");
  EXPECT_DOUBLE_EQ(o.period_s, 2.5);
  EXPECT_EQ(o.window_px, 7);
  EXPECT_EQ(o.budget, 12);
  EXPECT_FALSE(o.enabled);
  EXPECT_EQ(o.heuristic, "euclidean");
  EXPECT_EQ(o.mode, Mode::kCareful);
  ASSERT_TRUE(o.cap_mps.has_value());
  EXPECT_DOUBLE_EQ(*o.cap_mps, 0.8);
  EXPECT_DOUBLE_EQ(o.lo, 0.2);
  EXPECT_DOUBLE_EQ(o.hi, 1.0);  // absent: default
  EXPECT_DOUBLE_EQ(o.inner.gain, 1.0);
  EXPECT_EQ(o.inner.count, 4);
  ASSERT_EQ(o.entries.size(), 1u);
  EXPECT_EQ(o.entries[0].name, "x");
  EXPECT_TRUE(o.entries[0].position_m.isApprox(Eigen::Vector3d(1, 2, 3)));

  const Outer d = Decode("{}\n");  // no section: every default
  EXPECT_DOUBLE_EQ(d.period_s, 0.5);
  EXPECT_FALSE(d.cap_mps.has_value());
  EXPECT_EQ(d.entries.size(), 2u);
}

TEST(SettingsTest, UnknownKeysAreErrorsWithFileLineAndDottedKey) {
  EXPECT_EQ(DecodeError("outer:\n  perod_s: 1\n"), "t.yaml:2:3: outer.perod_s: unknown key");
  EXPECT_EQ(DecodeError("outer:\n  inner:\n    gian: 1\n"), "t.yaml:3:5: outer.inner.gian: unknown key");
  EXPECT_EQ(DecodeError("outer:\n  limits:\n    mid: 1\n"), "t.yaml:3:5: outer.limits.mid: unknown key");
  EXPECT_EQ(DecodeError("outer:\n  entries:\n    - {nme: x}\n"), "t.yaml:3:8: outer.entries[0].nme: unknown key");
  EXPECT_EQ(DecodeError("outer:\n  old_key: 1\n"), "t.yaml:2:3: outer.old_key: no longer a setting: it is `period_s` now");
}

TEST(SettingsTest, BadValuesNameTheKeyAndTheRule) {
  EXPECT_EQ(DecodeError("outer:\n  window_px: 8\n"), "t.yaml:2:3: outer.window_px: 8 is not odd");
  EXPECT_EQ(DecodeError("outer:\n  heuristic: astar\n"),
            "t.yaml:2:3: outer.heuristic: 'astar' is not one of: grid, euclidean");
  EXPECT_EQ(DecodeError("outer:\n  mode: slow\n"), "t.yaml:2:3: outer.mode: 'slow' is not one of: fast, careful");
  EXPECT_EQ(DecodeError("outer:\n  budget: 1.5\n"), "t.yaml:2:3: outer.budget: expected a whole number, got 1.5");
  EXPECT_EQ(DecodeError("outer:\n  entries: []\n"), "t.yaml:2:3: outer.entries: expected 1 to 3 entries, got 0");
  EXPECT_EQ(DecodeError("outer:\n  entries:\n    - {name: x}\n    - {position_m: [0, 0, 1]}\n"),
            "t.yaml:4:7: outer.entries[1]: missing required key 'name'");
  EXPECT_EQ(DecodeError("outer:\n  entries:\n    - {position_m: [0, 0, 0]}\n"),
            "t.yaml:3:8: outer.entries[0].position_m: element 2 (0) is out of range: must be (0, 5]");
  EXPECT_THAT(DecodeError("outer:\n  enabled: 1\n"), HasSubstr("t.yaml:2:3: outer.enabled: expected true or false"));
}

// The decoder and Validate() say the same of a value out of range: decoded,
// the message adds the file, line and column.
TEST(SettingsTest, DecoderAndValidateRejectTheSameWay) {
  struct Case {
    std::string yaml;
    std::function<void(Outer&)> set;
    std::string what;  // key: what
  };
  const std::vector<Case> cases = {
      {"outer:\n  period_s: 11\n", [](Outer& o) { o.period_s = 11; }, "outer.period_s: 11 is out of range: must be (0, 10]"},
      {"outer:\n  window_px: 8\n", [](Outer& o) { o.window_px = 8; }, "outer.window_px: 8 is not odd"},
      {"outer:\n  budget: 0\n", [](Outer& o) { o.budget = 0; }, "outer.budget: 0 is out of range: must be greater than 0"},
      {"outer:\n  cap_mps: -1\n", [](Outer& o) { o.cap_mps = -1; },
       "outer.cap_mps: -1 is out of range: must be greater than 0"},
      {"outer:\n  limits:\n    hi: 2\n", [](Outer& o) { o.hi = 2; }, "outer.limits.hi: 2 is out of range: must be [0, 1]"},
      {"outer:\n  inner:\n    count: 11\n", [](Outer& o) { o.inner.count = 11; },
       "outer.inner.count: 11 is out of range: must be [1, 10]"},
      {"outer:\n  heuristic: astar\n", [](Outer& o) { o.heuristic = "astar"; },
       "outer.heuristic: 'astar' is not one of: grid, euclidean"},
  };
  for (const Case& c : cases) {
    Outer o;
    c.set(o);
    EXPECT_EQ(ValidateError(o), c.what) << c.yaml;
    const std::string decoded = DecodeError(c.yaml);
    EXPECT_THAT(decoded, ::testing::MatchesRegex("t\\.yaml:[0-9]+:[0-9]+: .*")) << c.yaml;
    EXPECT_EQ(decoded.substr(decoded.find(": ") + 2), c.what) << c.yaml;
  }
  Outer entries;
  entries.entries.assign(4, Entry{});
  EXPECT_EQ(ValidateError(entries), "outer.entries: expected 1 to 3 entries, got 4");
  Outer low;
  low.entries[1].position_m.z() = 0;
  EXPECT_EQ(ValidateError(low), "outer.entries[1].position_m: element 2 (0) is out of range: must be (0, 5]");
  EXPECT_EQ(ValidateError(Outer{}), "no error");
}

TEST(SettingsTest, RulesAreLocatedAtTheirSection) {
  EXPECT_EQ(DecodeError("outer:\n  limits: {lo: 0.8, hi: 0.2}\n"),
            "t.yaml:1:1: outer: limits.lo (0.8) must not exceed limits.hi (0.2)");
  Outer o;
  o.lo = 0.8;
  o.hi = 0.2;
  EXPECT_EQ(ValidateError(o), "outer: limits.lo (0.8) must not exceed limits.hi (0.2)");
}

// A top-level declaration of a file (path ""), a part of the file, with a
// rule between two sections: decoded, the rule names the file alone.
struct Top {
  Outer outer;
  static const Settings<Top>& Declaration() {
    static const Settings<Top> s = [] {
      Settings<Top> s("", "the file's top level");
      s.Part("test");
      s.Section(&Top::outer);
      s.Rules([](const Top& t, const SettingsRules& r) {
        r.Require(t.outer.inner.count <= t.outer.window_px, "outer.inner.count must not exceed outer.window_px");
      });
      return s;
    }();
    return s;
  }
};

TEST(SettingsTest, TopLevelRulesNameTheFile) {
  YamlMap root = YamlMap::LoadString("other: 1\nouter:\n  inner: {count: 9}\n", "t.yaml");
  try {
    Top::Declaration().FromParent(root);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml: outer.inner.count must not exceed outer.window_px");
  }
  Top t;
  t.outer.inner.count = 9;
  EXPECT_THROW(Top::Declaration().Validate(t), ConfigError);
}

// A base struct's settings are a part of a section its derived struct owns;
// another declaration reads them from the same keys; a section can check the
// keys of a part that lives alongside it.
struct Geometry {
  double length_m = 1.0;
  static const Settings<Geometry>& Declaration() {
    static const Settings<Geometry> s = [] {
      Settings<Geometry> s("body", "the shared part");
      s.Part("geometry");
      s.Field("length_m", &Geometry::length_m, Range::LeftOpen(0, 5), "m", "length");
      return s;
    }();
    return s;
  }
};

struct Body : Geometry {
  double mass_kg = 100.0;
  static const Settings<Body>& Declaration() {
    static const Settings<Body> s = [] {
      Settings<Body> s("body", "the owner");
      s.Field("mass_kg", &Body::mass_kg, Range::Positive(), "kg", "mass");
      s.Include(Geometry::Declaration());
      return s;
    }();
    return s;
  }
};

struct BodyNotes {
  double color = 0.5;
  static const Settings<BodyNotes>& Declaration() {
    static const Settings<BodyNotes> s = [] {
      Settings<BodyNotes> s("body", "checked alongside");
      s.Part("notes");
      s.Field("color", &BodyNotes::color, Range::Closed(0, 1), "", "a colour");
      return s;
    }();
    return s;
  }
};

TEST(SettingsTest, PartsIncludesAndSectionsAlongside) {
  YamlMap root = YamlMap::LoadString("body:\n  mass_kg: 50\n  length_m: 2\n", "t.yaml");
  const Body body = Body::Declaration().FromParent(root);
  EXPECT_DOUBLE_EQ(body.mass_kg, 50);
  EXPECT_DOUBLE_EQ(body.length_m, 2);
  const Geometry g = Geometry::Declaration().FromParent(root);  // the part reads its keys only
  EXPECT_DOUBLE_EQ(g.length_m, 2);

  YamlMap typo = YamlMap::LoadString("body:\n  lenght_m: 2\n", "t.yaml");
  EXPECT_NO_THROW(Geometry::Declaration().FromParent(typo));  // not the part's to reject
  EXPECT_THROW(Body::Declaration().FromParent(typo), ConfigError);  // the owner rejects it
  YamlMap range = YamlMap::LoadString("body:\n  length_m: 7\n", "t.yaml");
  try {
    Body::Declaration().FromParent(range);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:2:3: body.length_m: 7 is out of range: must be (0, 5]");
  }
  Body b;
  b.length_m = 7;
  EXPECT_THROW(Body::Declaration().Validate(b), ConfigError);
}

struct Owner {
  double mass_kg = 1.0;
  static const Settings<Owner>& Declaration() {
    static const Settings<Owner> s = [] {
      Settings<Owner> s("body", "an owner with a part alongside");
      s.Field("mass_kg", &Owner::mass_kg, Range::Positive(), "kg", "mass");
      s.Alongside(BodyNotes::Declaration());
      return s;
    }();
    return s;
  }
};

TEST(SettingsTest, AnOwnerChecksThePartAlongsideIt) {
  YamlMap ok = YamlMap::LoadString("body:\n  mass_kg: 2\n  color: 0.2\n", "t.yaml");
  EXPECT_DOUBLE_EQ(Owner::Declaration().FromParent(ok).mass_kg, 2);
  EXPECT_DOUBLE_EQ(BodyNotes::Declaration().FromParent(ok).color, 0.2);
  YamlMap bad = YamlMap::LoadString("body:\n  color: 2\n", "t.yaml");
  EXPECT_THROW(Owner::Declaration().FromParent(bad), ConfigError);
}

TEST(SettingsTest, TablesComeFromTheDeclaration) {
  const std::vector<SettingsTable> tables = Outer::Declaration().Tables();
  ASSERT_EQ(tables.size(), 3u);
  EXPECT_EQ(tables[0].id, "outer");
  EXPECT_EQ(tables[1].id, "outer.inner");
  EXPECT_EQ(tables[2].id, "outer.entries[]");
  ASSERT_FALSE(tables[2].rows.empty());
  EXPECT_EQ(tables[2].rows[0].key, "name");
  EXPECT_EQ(tables[2].rows[0].default_text, "required");
  std::vector<std::string> keys;
  for (const SettingRow& r : tables[0].rows) keys.push_back(r.key);
  EXPECT_THAT(keys, ::testing::ElementsAre("period_s", "window_px", "budget", "enabled", "heuristic", "mode", "cap_mps",
                                           "limits.lo", "limits.hi", "entries"));
  const SettingRow& window = tables[0].rows[1];
  EXPECT_EQ(window.default_text, "5");
  EXPECT_EQ(window.range_text, "[3, 99], odd");
  EXPECT_EQ(window.unit, "px");
  EXPECT_EQ(tables[0].rows[0].range_text, "(0, 10]");
  EXPECT_EQ(tables[0].rows[2].default_text, "3000000");
  EXPECT_EQ(tables[0].rows[2].range_text, "> 0");
  EXPECT_EQ(tables[0].rows[4].default_text, "`grid`");
  EXPECT_EQ(tables[0].rows[4].range_text, "`grid`, `euclidean`");
  EXPECT_EQ(tables[0].rows[6].default_text, "none");
  EXPECT_EQ(tables[0].rows[9].default_text, "2 entries");
  EXPECT_EQ(tables[2].rows[1].default_text, "[0, 0, 1]");
  EXPECT_EQ(tables[2].rows[1].range_text, "x any, y any, z (0, 5]");
  // A part is told apart from its section's owner; an included part's rows are the owner's.
  ASSERT_EQ(Body::Declaration().Tables().size(), 1u);
  EXPECT_EQ(Body::Declaration().Tables()[0].rows.size(), 2u);
  EXPECT_EQ(Geometry::Declaration().Tables()[0].id, "body#geometry");

  const std::string md = MarkdownTable(Inner::Declaration().Tables()[0]);
  EXPECT_EQ(md,
            "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n"
            "| `gain` | — | 1 | > 0 | a gain |\n| `count` | — | 3 | [1, 10] | a count |\n");
  EXPECT_EQ(PlainListing(Inner::Declaration().Tables()[0]),
            "outer.inner.gain: 1  # > 0: a gain\nouter.inner.count: 3  # [1, 10]: a count\n");
}

TEST(SettingsTest, NumericSettingsReachEveryNumberOfTheSection) {
  std::vector<std::string> keys;
  for (const auto& n : Outer::Declaration().NumericSettings()) keys.push_back(n.key);
  EXPECT_THAT(keys, ::testing::ElementsAre("period_s", "window_px", "budget", "limits.lo", "limits.hi"));
  std::vector<std::string> body;
  for (const auto& n : Body::Declaration().NumericSettings()) body.push_back(n.key);
  EXPECT_THAT(body, ::testing::ElementsAre("mass_kg", "length_m"));
  Body b;
  Body::Declaration().NumericSettings()[1].set(b, 3.0);
  EXPECT_DOUBLE_EQ(b.length_m, 3.0);
}

TEST(SettingsFileTest, AnUnknownTopLevelSectionNamesFileLineAndKey) {
  const SettingsFile file("test file", {{"outer", "the outer section"}, {"other", "another"}});
  EXPECT_NO_THROW(file.Parse("outer: {}\nother: 1\n", "f.yaml"));
  try {
    file.Parse("outer: {}\n# a comment\noutre: {}\n", "f.yaml");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "f.yaml:3:1: outre: unknown key (expected one of: outer, other)");
  }
}

TEST(SettingsDocsTest, GeneratedBlocksParseAndReplace) {
  const std::string doc = "intro\n<!-- settings: a -->\nold a\n<!-- end settings -->\nmiddle\n"
                          "<!-- settings: b.c -->\n<!-- end settings -->\nend\n";
  const std::map<std::string, std::string> blocks = ParseGeneratedBlocks(doc, "d.md");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks.at("a"), "old a\n");
  EXPECT_EQ(blocks.at("b.c"), "");
  EXPECT_EQ(ReplaceGeneratedBlocks(doc, {{"a", "new a\n"}, {"b.c", "bc\n"}}, "d.md"),
            "intro\n<!-- settings: a -->\nnew a\n<!-- end settings -->\nmiddle\n"
            "<!-- settings: b.c -->\nbc\n<!-- end settings -->\nend\n");
  EXPECT_THAT([&] {
    try {
      ReplaceGeneratedBlocks(doc, {{"a", "x\n"}}, "d.md");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), HasSubstr("d.md:6: settings block 'b.c' names no settings table"));
  EXPECT_THROW(ParseGeneratedBlocks("<!-- settings: a -->\nno end\n", "d.md"), ConfigError);
  EXPECT_THROW(ParseGeneratedBlocks(doc + doc, "d.md"), ConfigError);
  EXPECT_EQ(ParseGeneratedBlocks(GeneratedBlock("x", "body\n"), "d.md").at("x"), "body\n");
}

}  // namespace
}  // namespace lagr
