// The job array script: array ranges, concurrency, the task's command and limits.
#include "tools/sweep/slurm_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lagr::tools {
namespace {

using ::testing::HasSubstr;

TEST(SlurmScriptTest, ArraySpecMergesRuns) {
  EXPECT_EQ(SlurmArraySpec({0, 1, 2, 3, 5, 7, 8, 9}, 2), "0-3,5,7-9%2");
  EXPECT_EQ(SlurmArraySpec({4}, 16), "4%16");
  EXPECT_THROW(SlurmArraySpec({}, 2), std::invalid_argument);
}

TEST(SlurmScriptTest, ScriptRunsOneCellATask) {
  SlurmScriptOptions o;
  o.lagr_program = "/opt/lagr/bin/lagr";
  o.sweep_dir = "/scratch/sweeps/smoke";
  o.job_name = "lagr-sweep-smoke";
  o.cells = {0, 1, 2, 3};
  o.concurrency = 2;
  o.cpus_per_task = 1;
  o.timeout_s = 600;
  const std::string s = SlurmArrayScript(o);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_THAT(s, HasSubstr("#SBATCH --array=0-3%2\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --cpus-per-task=1\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --time=15\n"));  // 10 min + 5
  EXPECT_THAT(s, HasSubstr("#SBATCH --output=/scratch/sweeps/smoke/slurm/%A_%a.out\n"));
  EXPECT_THAT(s, HasSubstr("exec '/opt/lagr/bin/lagr' sweep-cell '/scratch/sweeps/smoke' \"$SLURM_ARRAY_TASK_ID\" "
                           "--timeout-s 600\n"));
}

}  // namespace
}  // namespace lagr::tools
