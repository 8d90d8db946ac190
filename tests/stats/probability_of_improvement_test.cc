// Probability of improvement (lower is better) on samples worked out by hand.
#include "tools/stats/probability_of_improvement.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace lagr::stats {
namespace {

TEST(ProbabilityOfImprovementTest, CountsWinsOverAllPairsTiesHalf) {
  // x = {1, 3}, y = {2, 3}: pairs (1,2) win, (1,3) win, (3,2) loss, (3,3) tie -> 2.5 / 4.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({1, 3}, {2, 3}), 0.625);
  // Always faster, always slower, identical.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({1, 2}, {3, 4, 5}), 1.0);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({3, 4, 5}, {1, 2}), 0.0);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({2, 2}, {2}), 0.5);
  // x = {10, 20, 30}, y = {15, 25}: 10 beats both, 20 beats 25, 30 none -> 3 / 6.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({10, 20, 30}, {15, 25}), 0.5);
  // Complementary: P(x better) + P(y better) = 1.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({1, 4, 6}, {2, 4}) + ProbabilityOfImprovement({2, 4}, {1, 4, 6}), 1.0);
}

TEST(ProbabilityOfImprovementTest, EmptyThrows) {
  EXPECT_THROW(ProbabilityOfImprovement({}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace lagr::stats
