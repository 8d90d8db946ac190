// The stratified bootstrap: its interval covers the true mean of a synthetic
// distribution at about the stated rate; it resamples within strata only; the
// same seed gives the same interval, another seed another one.
#include "tools/stats/stratified_bootstrap.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "tools/common/seed_stream.h"
#include "tools/stats/robust_statistics.h"

namespace lagr::stats {
namespace {

double Uniform01(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

// Box-Muller by hand, so the samples are the same with any standard library.
double Normal(std::mt19937_64& rng, double mean, double sd) {
  const double u = Uniform01(rng), v = Uniform01(rng);
  return mean + sd * std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

double MeanOfAllStrata(const std::vector<Stratum>& strata) {
  std::vector<double> all;
  for (const Stratum& s : strata) {
    for (const Sample& x : s) all.push_back(x[0]);
  }
  return Mean(all);
}

TEST(StratifiedBootstrapTest, CoversTheTrueMeanAtAboutTheStatedRate) {
  // 400 data sets of 20 draws from N(10, 2); a 95 % interval of the mean each.
  // The percentile bootstrap undercovers slightly at this size (about 93-94 %
  // in theory); 400 repetitions have a standard error of about 1.1 %.
  const int repetitions = 400;
  int covered = 0;
  double width_sum = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    std::mt19937_64 rng = SeededStream(1234, r);
    Stratum s;
    for (int i = 0; i < 20; ++i) s.push_back({Normal(rng, 10.0, 2.0)});
    const Interval ci = StratifiedBootstrap({s}, MeanOfAllStrata, {1000, 0.95, MixSeed(99, r)});
    EXPECT_LE(ci.lower, ci.estimate);
    EXPECT_GE(ci.upper, ci.estimate);
    covered += (ci.lower <= 10.0 && 10.0 <= ci.upper) ? 1 : 0;
    width_sum += ci.upper - ci.lower;
  }
  const double coverage = static_cast<double>(covered) / repetitions;
  const double mean_width = width_sum / repetitions;
  std::printf("coverage %.3f, mean width %.3f (normal theory 2 * 1.96 * 2 / sqrt(20) = %.3f)\n", coverage, mean_width,
              2 * 1.96 * 2 / std::sqrt(20.0));
  EXPECT_GE(coverage, 0.90);
  EXPECT_LE(coverage, 0.98);
  EXPECT_NEAR(mean_width, 2 * 1.96 * 2 / std::sqrt(20.0), 0.2);
}

TEST(StratifiedBootstrapTest, ResamplesWithinEachStratum) {
  // Two strata of constant values: any resample keeps 2 samples of 1 and 2 of 5,
  // so the mean never moves. An unstratified bootstrap would spread from 1 to 5.
  const std::vector<Stratum> strata = {{{1.0}, {1.0}}, {{5.0}, {5.0}}};
  const Interval ci = StratifiedBootstrap(strata, MeanOfAllStrata, {500, 0.95, 7});
  EXPECT_DOUBLE_EQ(ci.estimate, 3.0);
  EXPECT_DOUBLE_EQ(ci.lower, 3.0);
  EXPECT_DOUBLE_EQ(ci.upper, 3.0);
}

TEST(StratifiedBootstrapTest, PairedValuesStayTogether) {
  // Each seed's pair has b = 2 a, so every resample's ratio of sums is exactly 2.
  const Stratum pairs = {{1.0, 2.0}, {3.0, 6.0}, {10.0, 20.0}};
  const Interval ci = StratifiedBootstrap(
      {pairs},
      [](const std::vector<Stratum>& s) {
        double a = 0, b = 0;
        for (const Sample& x : s[0]) a += x[0], b += x[1];
        return b / a;
      },
      {500, 0.95, 3});
  EXPECT_DOUBLE_EQ(ci.lower, 2.0);
  EXPECT_DOUBLE_EQ(ci.upper, 2.0);
}

TEST(StratifiedBootstrapTest, SameSeedSameIntervalOtherSeedOther) {
  const Stratum s = {{3.0}, {9.0}, {4.0}, {12.0}, {5.5}};
  const Interval a = StratifiedBootstrap({s}, MeanOfAllStrata, {2000, 0.95, 11});
  const Interval b = StratifiedBootstrap({s}, MeanOfAllStrata, {2000, 0.95, 11});
  const Interval c = StratifiedBootstrap({s}, MeanOfAllStrata, {2000, 0.95, 12});
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_TRUE(a.lower != c.lower || a.upper != c.upper);
  EXPECT_DOUBLE_EQ(a.estimate, 6.7);
}

TEST(StratifiedBootstrapTest, UniformIndexCoversTheRangeEvenly) {
  std::mt19937_64 rng = SeededStream(5, 0);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[UniformIndex(rng(), 7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400) << "a bucket of 7";
  EXPECT_EQ(UniformIndex(~0ULL, 7), 6u);
  EXPECT_EQ(UniformIndex(0, 7), 0u);
}

TEST(StratifiedBootstrapTest, EmptyStratumThrows) {
  EXPECT_THROW(StratifiedBootstrap({{}}, MeanOfAllStrata, {}), std::invalid_argument);
  EXPECT_THROW(StratifiedBootstrap({}, MeanOfAllStrata, {}), std::invalid_argument);
}

}  // namespace
}  // namespace lagr::stats
