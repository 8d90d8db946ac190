#include "tools/common/yaml_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/atomic_file.h"

#include <filesystem>
#include <functional>

namespace lagr {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& yaml, const std::function<void(YamlMap&)>& read) {
  try {
    YamlMap m = YamlMap::LoadString(yaml, "test.yaml");
    read(m);
    m.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlMapTest, ReadsValuesAndDefaults) {
  YamlMap m = YamlMap::LoadString("a: 2.5\nb: 3\nname: x\nv: [1, 2]\n", "t.yaml");
  EXPECT_DOUBLE_EQ(m.Get("a", 0.0), 2.5);
  EXPECT_EQ(m.GetInt("b", 0), 3);
  EXPECT_EQ(m.GetString("name", ""), "x");
  EXPECT_EQ(m.GetVector2("v", {0, 0}), Eigen::Vector2d(1, 2));
  EXPECT_DOUBLE_EQ(m.Get("missing", 7.0), 7.0);
  EXPECT_NO_THROW(m.Finish());
}

TEST(YamlMapTest, UnknownKeyNamesLineAndKey) {
  EXPECT_EQ(ErrorOf("a: 1\nsub:\n  typo: 2\n",
                    [](YamlMap& m) {
                      m.Get("a", 0.0);
                      m.RequireMap("sub").Finish();
                    }),
            "test.yaml:3:3: sub.typo: unknown key");
}

TEST(YamlMapTest, RejectUnknownKeysReportsTheTypoBeforeAMissingKey) {
  EXPECT_EQ(ErrorOf("a: 1\nsub:\n  strat: 2\n",
                    [](YamlMap& m) {
                      m.Get("a", 0.0);
                      YamlMap sub = m.RequireMap("sub");
                      sub.RejectUnknownKeys({"start", "goal"});
                      sub.Require("start");
                    }),
            "test.yaml:3:3: sub.strat: unknown key (expected one of: start, goal)");
}

TEST(YamlMapTest, OutOfRangeNamesValueAndRange) {
  EXPECT_EQ(ErrorOf("fps: 0\n", [](YamlMap& m) { m.Get("fps", 5.0, Range::Positive()); }),
            "test.yaml:1:1: fps: 0 is out of range: must be greater than 0");
}

TEST(YamlMapTest, WrongTypeIsReported) {
  EXPECT_THAT(ErrorOf("fps: fast\n", [](YamlMap& m) { m.Get("fps", 5.0); }),
              HasSubstr("fps: expected a number, got 'fast'"));
  EXPECT_THAT(ErrorOf("flag: 3\n", [](YamlMap& m) { m.GetBool("flag", false); }),
              HasSubstr("flag: expected true or false"));
}

TEST(YamlMapTest, MissingRequiredKeyIsReported) {
  EXPECT_THAT(ErrorOf("a: 1\n", [](YamlMap& m) { m.Get("a", 0.0); m.Require("b"); }),
              HasSubstr("missing required key 'b'"));
}

TEST(YamlMapTest, SyntaxErrorNamesLine) {
  EXPECT_THAT(ErrorOf("a: [1, 2\nb: 3\n", [](YamlMap&) {}), HasSubstr("test.yaml:"));
}

TEST(YamlMapTest, ReadsListsOfScalarsAndMixedLists) {
  YamlMap m = YamlMap::LoadString("w: [a, b]\nn: [1, 2, 3]\nm: [x, {name: y}]\nr: {from: 1}\n", "t.yaml");
  EXPECT_EQ(m.GetStringList("w"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(m.GetIntList("n", Range::Positive()), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(m.IsMap("r"));
  EXPECT_FALSE(m.IsMap("n"));
  EXPECT_FALSE(m.IsMap("absent"));
  m.GetMap("r");
  const auto items = m.GetScalarOrMapList("m");
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].scalar, "x");
  ASSERT_TRUE(items[1].map.has_value());
  EXPECT_EQ(items[1].name, "m[1]");
  EXPECT_EQ(items[1].location, "t.yaml:3:8");
  EXPECT_TRUE(m.GetStringList("absent").empty());
  EXPECT_NO_THROW(m.Finish());
}

TEST(YamlMapTest, ListItemErrorsNameTheItem) {
  EXPECT_EQ(ErrorOf("n: [1, 2.5]\n", [](YamlMap& m) { m.GetIntList("n"); }),
            "test.yaml:1:8: n[1]: expected a whole number, got '2.5'");
  EXPECT_EQ(ErrorOf("n: [1, 0]\n", [](YamlMap& m) { m.GetIntList("n", Range::Positive()); }),
            "test.yaml:1:8: n[1]: 0 is out of range: must be greater than 0");
  EXPECT_EQ(ErrorOf("w: [a, {b: 1}]\n", [](YamlMap& m) { m.GetStringList("w"); }),
            "test.yaml:1:8: w[1]: expected a string, got a mapping");
  EXPECT_EQ(ErrorOf("w: a\n", [](YamlMap& m) { m.GetStringList("w"); }), "test.yaml:1:1: w: expected a list, got 'a'");
}

TEST(AtomicFileTest, WritesWholeFileAndLeavesNoTemporary) {
  const std::string dir = ::testing::TempDir() + "/atomic_file_test";
  const std::string path = dir + "/out.txt";
  WriteFileAtomically(path, std::string_view("hello"));
  WriteFileAtomically(path, std::string_view("world!"));
  EXPECT_EQ(ReadFileToString(path), "world!");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind in " << dir;
}

}  // namespace
}  // namespace lagr
