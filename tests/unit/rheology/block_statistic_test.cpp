// block_statistic: exact small cases, then white and AR(1) noise against their analytic errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/steady_state.hpp"

namespace meniscus::rheology {
namespace {

TEST(BlockStatistic, HandComputedEqualBlocks) {
  // Blocks {1,1} and {3,3}: block means 1 and 3, whose standard deviation is sqrt(2), so the
  // standard error is sqrt(2)/sqrt(2) = 1; sample variance of all four = 4/3.
  const std::vector<double> values{1, 1, 3, 3};
  const Statistic s = block_statistic(values, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_NEAR(s.standard_error, 1.0, 1e-15);
  EXPECT_NEAR(s.standard_deviation, std::sqrt(4.0 / 3.0), 1e-15);
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.blocks_used, 2u);
}

TEST(BlockStatistic, HandComputedUnequalBlocksKeepEverySample) {
  // 5 samples in 2 blocks: [0, 2) and [2, 5). Block means 1 and 4: SE = (3/sqrt(2))/sqrt(2) = 1.5.
  // The mean is that of all samples, 14/5.
  const std::vector<double> values{0, 2, 4, 4, 4};
  const Statistic s = block_statistic(values, 2);
  EXPECT_NEAR(s.mean, 2.8, 1e-15);
  EXPECT_NEAR(s.standard_error, 1.5, 1e-15);
  EXPECT_EQ(s.count, 5u);
}

TEST(BlockStatistic, FewerSamplesThanBlocksGivesTheNaiveError) {
  // Each sample is its own block: SE = sd / sqrt(n). Values 1, 2, 6: mean 3, sd = sqrt(7).
  const std::vector<double> values{1, 2, 6};
  const Statistic s = block_statistic(values, 10);
  EXPECT_EQ(s.blocks_used, 3u);
  EXPECT_NEAR(s.standard_deviation, std::sqrt(7.0), 1e-14);
  EXPECT_NEAR(s.standard_error, std::sqrt(7.0 / 3.0), 1e-14);
}

TEST(BlockStatistic, SingleSampleHasUnknownSpread) {
  const std::vector<double> values{0.3};
  const Statistic s = block_statistic(values);
  EXPECT_DOUBLE_EQ(s.mean, 0.3);
  EXPECT_TRUE(std::isnan(s.standard_error));
  EXPECT_TRUE(std::isnan(s.standard_deviation));
}

TEST(BlockStatistic, RejectsEmptyNonFiniteAndSingleBlock) {
  EXPECT_THROW(block_statistic(std::vector<double>{}), InputError);
  EXPECT_THROW(block_statistic(std::vector<double>{1.0, NAN, 2.0}), InputError);
  EXPECT_THROW(block_statistic(std::vector<double>{1.0, INFINITY}), InputError);
  EXPECT_THROW(block_statistic(std::vector<double>{1.0, 2.0}, 1), InputError);
}

TEST(BlockStatistic, WhiteNoiseStandardErrorIsSigmaOverRootN) {
  // iid N(0.3, 0.5^2). The block SE^2 with B = 10 blocks is sigma^2/n times chi^2_9 / 9, whose
  // relative spread is sqrt(2/9) = 47 %; averaged over 50 independent series it is 6.7 %, so the
  // mean of SE^2 must be within 20 % (3 sigma) of sigma^2 / n. The standard deviation of one
  // series of n = 2000 is within 3 sqrt(1 / (2n)) = 4.7 % of sigma.
  constexpr double sigma = 0.5;
  constexpr std::size_t n = 2000;
  constexpr int series = 50;
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> noise(0.3, sigma);
  double sum_se_squared = 0.0;
  for (int k = 0; k < series; ++k) {
    std::vector<double> values(n);
    for (double& v : values) v = noise(rng);
    const Statistic s = block_statistic(values);
    EXPECT_NEAR(s.standard_deviation, sigma, 3.0 * sigma / std::sqrt(2.0 * n));
    EXPECT_NEAR(s.mean, 0.3, 4.0 * sigma / std::sqrt(double(n)));
    sum_se_squared += s.standard_error * s.standard_error;
  }
  const double ratio = (sum_se_squared / series) / (sigma * sigma / n);
  EXPECT_NEAR(ratio, 1.0, 0.2);
}

TEST(BlockStatistic, CorrelatedNoiseErrorMatchesAr1Analytic) {
  // AR(1): x_t = rho x_{t-1} + e_t, e ~ N(0, 1), started stationary (variance 1 / (1 - rho^2)).
  // For n >> correlation length, the error of the mean is sigma sqrt((1 + rho) / ((1 - rho) n)).
  // With rho = 0.9, n = 2e5 and 100 blocks of 2000 samples (>> 1 / (1 - rho) = 10), the block
  // estimate scatters by sqrt(2/99) = 7 % and is biased low by ~1 % (finite blocks): 25 % band.
  // The naive sigma / sqrt(n) is smaller by sqrt(19) = 4.4.
  constexpr double rho = 0.9;
  constexpr std::size_t n = 200000;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> innovation(0.0, 1.0);
  const double sigma = 1.0 / std::sqrt(1.0 - rho * rho);
  std::vector<double> values(n);
  double x = sigma * innovation(rng);
  for (double& v : values) {
    x = rho * x + innovation(rng);
    v = x;
  }
  const Statistic s = block_statistic(values, 100);
  const double analytic = sigma * std::sqrt((1 + rho) / ((1 - rho) * n));
  const double naive = s.standard_deviation / std::sqrt(double(n));
  EXPECT_NEAR(s.standard_error / analytic, 1.0, 0.25);
  EXPECT_GT(s.standard_error, 3.0 * naive);
  EXPECT_NEAR(s.standard_deviation, sigma, 0.05 * sigma);
}

TEST(BlockStatistic, WindowStatisticUsesOnlyTheWindow) {
  const std::vector<double> values{100, 100, 1, 1, 3, 3};
  const Statistic s = window_statistic(values, SteadyWindow{2, 6, 0.0, 0.0}, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_NEAR(s.standard_error, 1.0, 1e-15);
  EXPECT_THROW(window_statistic(values, SteadyWindow{4, 7, 0.0, 0.0}), InputError);
}

}  // namespace
}  // namespace meniscus::rheology
