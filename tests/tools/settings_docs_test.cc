// The settings tables of docs/*.md are generated from the declarations: each
// block between `<!-- settings: ID -->` and `<!-- end settings -->` must be
// exactly what `lagr settings --markdown` prints for ID, and every table it
// prints must stand in the docs once. On a mismatch the test prints the
// difference; `lagr settings --update-docs docs` regenerates the blocks.
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"
#include "tools/common/settings_docs.h"

namespace lagr::tools {
namespace {

using test_support::ProgramRun;
using test_support::RunLagr;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The lines of `expected` and `actual` that differ, "-" expected, "+" actual.
std::string Difference(const std::string& expected, const std::string& actual) {
  const std::vector<std::string> a = Lines(expected), b = Lines(actual);
  std::string out;
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string* x = i < a.size() ? &a[i] : nullptr;
    const std::string* y = i < b.size() ? &b[i] : nullptr;
    if (x && y && *x == *y) continue;
    if (x) out += "- " + *x + "\n";
    if (y) out += "+ " + *y + "\n";
  }
  return out;
}

std::map<std::string, std::string> GeneratedTables() {
  const ProgramRun r = RunLagr("settings --markdown", ::testing::TempDir() + "/settings_docs_test");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  return ParseGeneratedBlocks(r.out, "lagr settings --markdown");
}

TEST(SettingsDocsTest, DocsTablesAreTheGeneratedOnes) {
  const std::map<std::string, std::string> generated = GeneratedTables();
  ASSERT_GE(generated.size(), 20u);
  std::map<std::string, std::string> where;  // table id -> doc holding it
  for (const auto& entry : std::filesystem::directory_iterator(LAGR_SOURCE_DIR "/docs")) {
    if (entry.path().extension() != ".md") continue;
    const std::string doc = "docs/" + entry.path().filename().string();
    for (const auto& [id, body] : ParseGeneratedBlocks(ReadFileToString(entry.path().string()), doc)) {
      EXPECT_EQ(where.count(id), 0u) << id << " stands in both " << where[id] << " and " << doc;
      where[id] = doc;
      const auto it = generated.find(id);
      if (it == generated.end()) {
        ADD_FAILURE() << doc << ": block '" << id << "' names no settings table";
        continue;
      }
      EXPECT_TRUE(body == it->second) << doc << ", table '" << id << "' differs from the declarations "
                                  << "(- docs, + generated; `lagr settings --update-docs docs` rewrites it):\n"
                                  << Difference(body, it->second);
    }
  }
  for (const auto& [id, body] : generated) EXPECT_EQ(where.count(id), 1u) << "table '" << id << "' is in no doc";
  // The four docs of the two files hold their tables.
  EXPECT_EQ(where["body"], "docs/vehicle.md");
  EXPECT_EQ(where["sensors.ir"], "docs/vehicle.md");
  EXPECT_EQ(where["planner.follower"], "docs/planner.md");
  EXPECT_EQ(where["perception"], "docs/learner.md");
  EXPECT_EQ(where["cameras"], "docs/cameras.md");
}

TEST(SettingsDocsTest, ThePlainListingNamesEveryKeyWithItsDefault) {
  const ProgramRun r = RunLagr("settings", ::testing::TempDir() + "/settings_docs_test_plain");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("body.mass_kg: 120  # kg, (0, 2000]: total mass\n"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("planner.ompl.planner: `bitstar`  # "));
  EXPECT_THAT(r.out, ::testing::HasSubstr("perception.stereo_options.block_size: 5  # px, [1, 21], odd: "));
  EXPECT_THAT(r.out, ::testing::HasSubstr("# vehicle file (vehicle/lagr.yaml)\n"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("# planner file (planner/planner.yaml)\n"));
}

}  // namespace
}  // namespace lagr::tools
