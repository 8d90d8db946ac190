// experiments/smoke.yaml as a Slurm job array on a one-node cluster (this
// test runs under tools/slurm/local_cluster.sh, which set SLURM_CONF): `lagr
// sweep --slurm` writes the array, sbatch submits it, the test waits on
// squeue, `lagr sweep --collect` summarizes; every cell's output_digest and
// run times, and the summary's bytes, must equal the local sweep's
// (tests/sweep_smoke/ leaves it in LAGR_BINARY_DIR/test-out/sweep_smoke).
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_run.h"
#include "tools/common/atomic_file.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

TEST(SlurmSweepTest, ArrayCellsEqualTheLocalSweep) {
  ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run under tools/slurm/local_cluster.sh (ctest -R slurm does)";
  const std::string local = lagr::test_support::BinaryDir() + "/test-out/sweep_smoke";
  ASSERT_TRUE(fs::is_regular_file(local + "/summary.json"))
      << "no local sweep in " << local << ": the sweep_smoke test sets it up (ctest runs it first)";
  const std::string dir = lagr::test_support::FreshDir("slurm_sweep");
  const std::string out = dir + "/out";
  const std::string lagr = lagr::test_support::LagrProgram();

  const auto written = lagr::test_support::RunCommand(
      lagr + " sweep experiments/smoke.yaml --out " + out + " --slurm --jobs 2 --cpus-per-task 1", dir + "/write");
  ASSERT_EQ(written.exit_status, 0) << written.err;
  EXPECT_THAT(ReadFileToString(out + "/sweep.sbatch"), HasSubstr("#SBATCH --array=0-3%2\n"));

  const auto submitted = lagr::test_support::RunCommand("sbatch --parsable " + out + "/sweep.sbatch", dir + "/submit");
  ASSERT_EQ(submitted.exit_status, 0) << submitted.err;
  const std::string job = Trim(submitted.out);
  ASSERT_FALSE(job.empty());
  const auto started = std::chrono::steady_clock::now();  // wall clock: only to give up waiting
  for (;;) {
    const auto queued = lagr::test_support::RunCommand("squeue -h -j " + job, dir + "/squeue");
    ASSERT_EQ(queued.exit_status, 0) << queued.err;
    if (Trim(queued.out).empty()) break;
    ASSERT_LT(std::chrono::steady_clock::now() - started, std::chrono::minutes(20)) << "still queued:\n" << queued.out;
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  int task_logs = 0;
  for (const auto& e : fs::directory_iterator(out + "/slurm")) {
    ++task_logs;
    std::printf("%s:\n%s", e.path().filename().c_str(), ReadFileToString(e.path()).c_str());
  }
  EXPECT_EQ(task_logs, 4);

  const auto collected =
      lagr::test_support::RunCommand(lagr + " sweep experiments/smoke.yaml --out " + out + " --collect", dir + "/collect");
  EXPECT_EQ(collected.exit_status, 0) << collected.out << collected.err;
  std::printf("%s", collected.out.c_str());

  for (const char* mode : {"learn", "geometry"}) {
    for (int seed : {1, 2}) {
      const std::string cell = std::string("/cells/quick/") + mode + "/seed-" + std::to_string(seed);
      ASSERT_TRUE(fs::is_regular_file(out + cell + "/results.json")) << cell << " did not complete under Slurm";
      const auto a = nlohmann::json::parse(ReadFileToString(local + cell + "/results.json"));
      const auto b = nlohmann::json::parse(ReadFileToString(out + cell + "/results.json"));
      EXPECT_EQ(b["output_digest"], a["output_digest"]) << cell;
      for (std::size_t k = 0; k < a["runs"].size(); ++k) {
        EXPECT_EQ(b["runs"][k]["time_s"], a["runs"][k]["time_s"]) << cell << " run " << k + 1;
      }
      std::printf("%s: local %s, slurm %s\n", cell.c_str(), a["output_digest"].get<std::string>().c_str(),
                  b["output_digest"].get<std::string>().c_str());
    }
  }
  // Same cells, so the same summary, byte for byte.
  EXPECT_EQ(ReadFileToString(out + "/summary.json"), ReadFileToString(local + "/summary.json"));
}

}  // namespace
}  // namespace lagr::tools
