// Interpolation in I: fitted laws with three or more simulations, log-linear with two.
#include "meniscus/twin/law_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "synthetic_points.hpp"

namespace meniscus::twin {
namespace {

using testing::KnownLaws;
using testing::point_on;

TEST(LawInterpolation, TwoNeighboursAreJoinedLinearlyInLogI) {
  const KnownLaws laws;
  const std::vector<SteadyPoint> sims{
      point_on(laws, Source::kSimulation, 1, 0.01, 4.83, 0.003, 0.002),
      point_on(laws, Source::kSimulation, 2, 0.1, 4.83, 0.004, 0.002)};
  const auto at = interpolate_in_inertial_number(sims, std::sqrt(0.01 * 0.1));
  ASSERT_TRUE(at);
  EXPECT_EQ(at->method, "log-linear");
  // Half-way in log I: the mean, error sqrt(0.5^2 0.003^2 + 0.5^2 0.004^2) = 0.0025.
  EXPECT_NEAR(at->mu_eff.value, 0.5 * (laws.mu(0.01) + laws.mu(0.1)), 1e-12);
  EXPECT_NEAR(at->mu_eff.standard_error, 0.0025, 1e-12);
  EXPECT_NEAR(at->solid_fraction.value, 0.5 * (laws.phi(0.01) + laws.phi(0.1)), 1e-12);
}

TEST(LawInterpolation, NoisySimulationsGiveTheLawWithinItsUncertainty) {
  const KnownLaws laws;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> mu_noise(0, 0.004), phi_noise(0, 0.002);
  int within = 0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<SteadyPoint> sims;
    for (double i : {0.002, 0.005, 0.01, 0.03, 0.1, 0.3}) {
      auto p = point_on(laws, Source::kSimulation, 1, i, 4.83, 0.004, 0.002);
      p.mu_eff.value += mu_noise(rng);
      p.solid_fraction.value += phi_noise(rng);
      sims.push_back(p);
    }
    const auto at = interpolate_in_inertial_number(sims, 0.02);
    ASSERT_TRUE(at);
    if (std::abs(at->mu_eff.value - laws.mu(0.02)) <= 2 * at->mu_eff.standard_error) ++within;
  }
  // 2 sigma covers ~95 %: allow a few misses.
  EXPECT_GE(within, trials * 8 / 10);
}

TEST(LawInterpolation, NeedsPointsOnBothSides) {
  const KnownLaws laws;
  const std::vector<SteadyPoint> sims{point_on(laws, Source::kSimulation, 1, 0.01, 4.83),
                                      point_on(laws, Source::kSimulation, 2, 0.02, 4.83),
                                      point_on(laws, Source::kSimulation, 3, 0.05, 4.83)};
  EXPECT_FALSE(interpolate_in_inertial_number(sims, 0.005));
  EXPECT_FALSE(interpolate_in_inertial_number(sims, 0.06));
  EXPECT_TRUE(interpolate_in_inertial_number(sims, 0.03));
  EXPECT_FALSE(interpolate_in_inertial_number(sims, -1));
}

}  // namespace
}  // namespace meniscus::twin
