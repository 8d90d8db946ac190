// Models carried from one course to another, swept for real: `lagr sweep
// --jobs 2` on quick and flat, one run each; the carried cell on flat waits
// for its source cell on quick, starts run 1 from that cell's memory file,
// and the summary compares it with learn starting cold.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

TEST(CarriedSweepTest, CarriedModelsStartFromTheSourceCellsMemory) {
  const std::string dir = lagr::test_support::FreshDir("sweep_carried");
  const std::string experiment = lagr::test_support::SourceDir() + "/tests/data/experiments/carried_quick_flat.yaml";
  const auto r = lagr::test_support::RunCommand(
      lagr::test_support::LagrProgram() + " sweep " + experiment + " --out " + dir + "/out --jobs 2 --quiet", dir);
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const std::string memory = fs::absolute(dir + "/out/cells/quick/learn/seed-1/memory.lagrmem").lexically_normal();
  EXPECT_TRUE(fs::is_regular_file(memory));
  const nlohmann::json carried =
      nlohmann::json::parse(ReadFileToString(dir + "/out/cells/flat/learn-carried/seed-1/results.json"));
  EXPECT_EQ(carried["models_file"], memory) << carried.dump(2).substr(0, 2000);
  EXPECT_GE(carried["start_models"].get<int>(), 1);
  const nlohmann::json cold = nlohmann::json::parse(ReadFileToString(dir + "/out/cells/flat/learn/seed-1/results.json"));
  EXPECT_TRUE(cold["models_file"].is_null());
  EXPECT_EQ(cold["start_models"].get<int>(), 0);
  EXPECT_FALSE(fs::exists(dir + "/out/cells/quick/learn-carried")) << "no carried cell on the source world";
  const nlohmann::json summary = nlohmann::json::parse(ReadFileToString(dir + "/out/summary.json"));
  int found = 0;
  for (const nlohmann::json& c : summary["comparisons"]) {
    if (c["mode"] == "learn-carried" && c["baseline"] == "learn" && c["world"] == "flat" && c["run"] == 1) {
      ++found;
      EXPECT_EQ(c["paired_seeds"].get<int>(), 1) << c.dump();
    }
  }
  EXPECT_EQ(found, 1) << summary["comparisons"].dump(1).substr(0, 3000);
}

}  // namespace
}  // namespace lagr::tools
