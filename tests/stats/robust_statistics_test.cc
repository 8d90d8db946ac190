// Median, interquartile mean and quantiles against values worked out by hand
// (and, for the IQM, scipy.stats.trim_mean(x, 0.25) as rliable uses it).
#include "tools/stats/robust_statistics.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace lagr::stats {
namespace {

TEST(RobustStatisticsTest, MedianOfOddAndEvenLists) {
  EXPECT_DOUBLE_EQ(Median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(Median({7.0}), 7.0);
}

TEST(RobustStatisticsTest, InterquartileMeanDropsAQuarterAtEachEnd) {
  // n = 8: drop 2 at each end, mean of 3, 4, 5, 6.
  EXPECT_DOUBLE_EQ(InterquartileMean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);
  // n = 5: floor(5 / 4) = 1 at each end: mean of 2, 3, 4; the outlier is gone.
  EXPECT_DOUBLE_EQ(InterquartileMean({100, 2, 3, 4, 1}), 3.0);
  // n = 10: drop 2 at each end: mean of 3..8 = 5.5, although the top value is huge.
  EXPECT_DOUBLE_EQ(InterquartileMean({1, 2, 3, 4, 5, 6, 7, 8, 9, 1000}), 5.5);
  // n < 4 drops nothing: the mean.
  EXPECT_DOUBLE_EQ(InterquartileMean({1, 2, 9}), 4.0);
  EXPECT_DOUBLE_EQ(InterquartileMean({55.667, 23.804}), (55.667 + 23.804) / 2);
}

TEST(RobustStatisticsTest, QuantileInterpolatesLinearly) {
  // numpy.percentile([1, 2, 3, 4], 25) = 1.75, 95 -> 3.85.
  EXPECT_DOUBLE_EQ(Quantile({4, 3, 2, 1}, 0.25), 1.75);
  EXPECT_NEAR(Quantile({4, 3, 2, 1}, 0.95), 3.85, 1e-12);
  EXPECT_DOUBLE_EQ(Quantile({4, 3, 2, 1}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile({4, 3, 2, 1}, 1.0), 4.0);
}

TEST(RobustStatisticsTest, EmptyListsAndBadQuantilesThrow) {
  EXPECT_THROW(Median({}), std::invalid_argument);
  EXPECT_THROW(InterquartileMean({}), std::invalid_argument);
  EXPECT_THROW(Mean({}), std::invalid_argument);
  EXPECT_THROW(Quantile({1.0}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace lagr::stats
