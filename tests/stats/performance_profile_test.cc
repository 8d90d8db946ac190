// Performance profiles: the share of runs within each time, failures never.
#include "tools/stats/performance_profile.h"

#include <gtest/gtest.h>

namespace lagr::stats {
namespace {

TEST(PerformanceProfileTest, ShareOfRunsWithinEachTime) {
  const std::vector<ProfileRun> runs = {{20.0, true}, {30.0, true}, {40.0, true}, {180.0, false}};
  const std::vector<double> f = PerformanceProfile(runs, {10.0, 20.0, 35.0, 40.0, 1000.0});
  EXPECT_EQ(f, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 0.75}));
  EXPECT_EQ(PerformanceProfile({}, {1.0, 2.0}), (std::vector<double>{0.0, 0.0}));
}

}  // namespace
}  // namespace lagr::stats
