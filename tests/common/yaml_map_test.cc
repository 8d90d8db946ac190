#include "tools/common/yaml_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/atomic_file.h"
#include "tools/common/io_error.h"

#include <filesystem>
#include <fstream>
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

// ---- what loading rejects before any key is read ------------------------------

std::string LoadError(const std::string& yaml) { return ErrorOf(yaml, [](YamlMap&) {}); }

TEST(YamlMapTest, DuplicateKeyNamesTheSecondOccurrenceAndTheFirst) {
  EXPECT_EQ(LoadError("a: 1\nb: 2\na: 3\n"), "test.yaml:3:1: a: key given twice (first at line 1, column 1)");
  EXPECT_EQ(LoadError("course: {goal: [5, 0], goal: [6, 0]}\n"),
            "test.yaml:1:24: course.goal: key given twice (first at line 1, column 10)");
}

TEST(YamlMapTest, DuplicateKeyIsFoundInNestedMappingsAndListsOfMappings) {
  EXPECT_EQ(LoadError("terrain:\n  noise:\n    octaves: 2\n    octaves: 3\n"),
            "test.yaml:4:5: terrain.noise.octaves: key given twice (first at line 3, column 5)");
  EXPECT_EQ(LoadError("items:\n  - {x: 1}\n  - {y: 1, y: 2}\n"),
            "test.yaml:3:12: items[1].y: key given twice (first at line 3, column 6)");
  EXPECT_EQ(LoadError("lists: [[{k: 1}], [{k: 1, j: 2, k: 3}]]\n"),
            "test.yaml:1:33: lists[1][0].k: key given twice (first at line 1, column 21)");
  // Even in a mapping no reader asks for: the file is wrong either way.
  EXPECT_THAT(LoadError("unread: {p: 1, p: 2}\n"), HasSubstr("test.yaml:1:16: unread.p: key given twice"));
}

TEST(YamlMapTest, AliasesAreCheckedOnceAndASelfReferenceDoesNotHang) {
  EXPECT_EQ(LoadError("base: &b {x: 1, x: 2}\nuse: [*b, *b]\n"),
            "test.yaml:1:17: base.x: key given twice (first at line 1, column 11)");
  YamlMap m = YamlMap::LoadString("loop: &l [*l, *l]\nok: 1\n", "test.yaml");
  EXPECT_EQ(m.GetInt("ok", 0), 1);
  EXPECT_THAT(ErrorOf("loop: &l [*l, *l]\n", [](YamlMap& r) { r.RequirePointList("loop", 1); }),
              HasSubstr("loop: expected a number, got a list"));
}

TEST(YamlMapTest, AKeyMustBeAString) {
  EXPECT_EQ(LoadError("? [1, 2]\n: 3\n"), "test.yaml:1:3: <top level>: a key must be a string, got a list");
  EXPECT_EQ(LoadError("sub:\n  ~: 3\n"), "test.yaml:2:3: sub: a key must be a string, got null");
}

TEST(YamlMapTest, EmptyAndBinaryTextAreRejectedWithTheirPlace) {
  EXPECT_EQ(LoadError(""), "test.yaml: the file is empty (expected a YAML mapping)");
  EXPECT_EQ(LoadError(std::string("a: 1\n\0\x01", 7)),
            "test.yaml:2:1: not a YAML text file: byte 0x00 is a control character");
  EXPECT_EQ(LoadError("a: 1\nname: \xff\n"), "test.yaml:2:7: not a YAML text file: byte 0xff is not UTF-8");
  EXPECT_EQ(LoadError("a: \xc3\n"), "test.yaml:1:4: not a YAML text file: byte 0xc3 is not UTF-8")
      << "a sequence cut short";
  EXPECT_EQ(LoadError("a: \xed\xa0\x80\n"), "test.yaml:1:4: not a YAML text file: byte 0xed is not UTF-8")
      << "a UTF-16 surrogate";
  YamlMap m = YamlMap::LoadString("\xef\xbb\xbfname: caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x8c\xb2\r\n", "test.yaml");
  EXPECT_EQ(m.GetString("name", ""), "caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x8c\xb2") << "UTF-8 with a byte-order mark";
}

TEST(YamlMapTest, AFileLargerThanTheLimitIsRejectedBeforeParsing) {
  const std::string big(YamlMap::kMaxFileBytes + 1, '#');
  EXPECT_EQ(LoadError(big), "test.yaml: 4194305 bytes is too large: a YAML input may have at most 4194304 bytes (4 MiB)");
  const std::string dir = ::testing::TempDir() + "/yaml_map_limits";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/big.yaml";
  std::ofstream(path) << big;
  try {
    YamlMap::LoadFile(path);
    ADD_FAILURE() << "a file of " << big.size() << " bytes was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": 4194305 bytes is too large: a YAML input may have at most "
                                            "4194304 bytes (4 MiB)");
  }
}

std::string LoadFileError(const std::string& path) {
  try {
    YamlMap::LoadFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(YamlMapTest, ADirectoryAMissingFileAndAnUnreadableFileNameTheFile) {
  const std::string dir = ::testing::TempDir() + "/yaml_map_inputs";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(LoadFileError(dir), dir + ": is a directory, not a YAML file");
  EXPECT_EQ(LoadFileError(dir + "/none.yaml"), dir + "/none.yaml: cannot open file: No such file or directory");
  // Reading /proc/self/mem at offset 0 fails (nothing is mapped there), even for root.
  EXPECT_EQ(LoadFileError("/proc/self/mem"), "/proc/self/mem: cannot read: Input/output error");
  std::ofstream(dir + "/empty.yaml").flush();
  EXPECT_EQ(LoadFileError(dir + "/empty.yaml"), dir + "/empty.yaml: the file is empty (expected a YAML mapping)");
}

TEST(YamlMapTest, ListsLongerThanTheirLimitAreRejectedBeforeDecoding) {
  EXPECT_EQ(ErrorOf("poly: [[0, 0], [1, 0], [1, 1], [0, 1]]\n", [](YamlMap& m) { m.RequirePointList("poly", 3, 3); }),
            "test.yaml:1:1: poly: 4 points are too many: at most 3 are allowed");
  EXPECT_EQ(ErrorOf("items: [{a: 1}, {a: 2}, x]\n", [](YamlMap& m) { m.GetMapList("items", 2); }),
            "test.yaml:1:1: items: 3 entries are too many: at most 2 are allowed");
}

TEST(AtomicFileTest, AnOutputThatCannotBeWrittenIsAnIoErrorNamingIt) {
  const std::string dir = ::testing::TempDir() + "/atomic_file_io_error";
  std::filesystem::create_directories(dir);
  const std::string blocker = dir + "/a_file";
  WriteFileAtomically(blocker, std::string_view("x"));
  try {
    WriteFileAtomically(blocker + "/out.json", std::string_view("{}"));
    ADD_FAILURE() << "wrote below a regular file";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), blocker + ": cannot create directory: Not a directory");
  }
  try {
    CreateOutputDirectory(blocker + "/sub");
    ADD_FAILURE() << "made a folder below a regular file";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), blocker + "/sub: cannot create directory: Not a directory");
  }
}

TEST(AtomicFileTest, ReadingADirectoryOrAMissingFileIsAConfigErrorNamingIt) {
  const std::string dir = ::testing::TempDir() + "/atomic_file_read";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(
      {
        try {
          ReadFileToString(dir);
        } catch (const ConfigError& e) {
          EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a file");
          throw;
        }
      },
      ConfigError);
  EXPECT_THROW(ReadFileToString(dir + "/none"), ConfigError);
}

}  // namespace
}  // namespace lagr
