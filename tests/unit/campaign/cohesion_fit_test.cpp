// Eq. 9 on a campaign's points: synthetic mu_0 = mu_MC + C* / P* with known values, recovered
// per liquid content from the lowest-I points.
#include "meniscus/campaign/cohesion_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meniscus::campaign {
namespace {

// A deterministic +-1 pattern of "noise", so that the fit has a scatter to estimate.
double wiggle(int i) {
  return (i % 2 == 0 ? 1.0 : -1.0) * (1 + (i % 3)) / 3.0;
}

TEST(CohesionFit, RecoversMohrCoulombPerLiquidContentFromTheLowestInertialNumber) {
  const double mu_mc = 0.30;
  const double cohesion[] = {0.15, 0.25, 0.40};  // C* per liquid content 0.015, 0.03, 0.075
  const double liquid_contents[] = {0.015, 0.03, 0.075};
  const double pressures[] = {1, 2, 5, 10, 20};
  const double noise = 0.002;
  std::vector<CampaignPoint> points;
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    for (double p : pressures) {
      const double mu_0 = mu_mc + cohesion[k] / p;
      // The lowest I carries the quasistatic value; the higher I points lie far above it.
      points.push_back({liquid_contents[k], p, 0.001, mu_0 + noise * wiggle(n++), noise});
      points.push_back({liquid_contents[k], p, 0.1, mu_0 + 0.2, noise});
    }
  }
  points.push_back({std::nullopt, std::nullopt, 0.001, 0.29, noise});  // dry: not in the fit

  const auto fits = fit_cohesion(points);
  ASSERT_EQ(fits.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(liquid_contents[k]);
    EXPECT_DOUBLE_EQ(fits[k].liquid_content, liquid_contents[k]);
    ASSERT_TRUE(fits[k].fit);
    ASSERT_EQ(fits[k].points.size(), 5u);
    EXPECT_DOUBLE_EQ(fits[k].points[0].inertial_number, 0.001);
    const auto& fit = *fits[k].fit;
    // Within 3 standard errors, and the errors are of the size the noise allows.
    EXPECT_NEAR(fit.mu_mc.value, mu_mc, 3 * fit.mu_mc.standard_error);
    EXPECT_NEAR(fit.cohesion.value, cohesion[k], 3 * fit.cohesion.standard_error);
    EXPECT_LT(fit.mu_mc.standard_error, 0.005);
    EXPECT_LT(fit.cohesion.standard_error, 0.01);
    // Tolerance stated: 0.01 in mu_MC and C* for noise 0.002.
    EXPECT_NEAR(fit.mu_mc.value, mu_mc, 0.01);
    EXPECT_NEAR(fit.cohesion.value, cohesion[k], 0.01);
  }
}

TEST(CohesionFit, ExactPointsAreRecoveredExactlyAndSmallPressuresCanBeLeftOut) {
  std::vector<CampaignPoint> points;
  for (double p : {0.5, 2.0, 4.0, 8.0})
    points.push_back({0.03, p, 0.001, 0.25 + 0.3 / p + (p < 1 ? 0.5 : 0), std::nullopt});
  const auto fits = fit_cohesion(points, 2.0);  // P* = 0.5 breaks Eq. 9 here, as in the paper
  ASSERT_EQ(fits.size(), 1u);
  ASSERT_TRUE(fits[0].fit);
  EXPECT_EQ(fits[0].points.size(), 3u);
  EXPECT_NEAR(fits[0].fit->mu_mc.value, 0.25, 1e-12);
  EXPECT_NEAR(fits[0].fit->cohesion.value, 0.3, 1e-12);
}

TEST(CohesionFit, OnePressureIsNoFit) {
  const std::vector<CampaignPoint> points = {{0.03, 2.0, 0.001, 0.4, std::nullopt},
                                             {0.03, 2.0, 0.01, 0.45, std::nullopt}};
  const auto fits = fit_cohesion(points);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_FALSE(fits[0].fit);
  EXPECT_FALSE(fits[0].note.empty());
  EXPECT_EQ(fits[0].points.size(), 1u);
}

}  // namespace
}  // namespace meniscus::campaign
