// Mohr-Coulomb fit (Eq. 9), Rumpf cohesion (Eq. 10) and the effective-stress prediction (Eq. 11).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/rheology/fits.hpp"

namespace meniscus::rheology {
namespace {

constexpr double kMuMc = 0.30;
constexpr double kCohesion = 0.35;
const std::vector<double> kReducedPressures{2, 3, 5, 8, 13, 20};  // Eq. 9 holds for P* >= 2

TEST(Cohesion, MohrCoulombRecoveredExactly) {
  std::vector<DataPoint> points;
  for (double p : kReducedPressures)
    points.push_back({p, mohr_coulomb_friction(p, kMuMc, kCohesion), std::nullopt});
  const MohrCoulombFit fit = fit_mohr_coulomb(points);
  EXPECT_NEAR(fit.mu_mc.value, kMuMc, 1e-12);
  EXPECT_NEAR(fit.cohesion.value, kCohesion, 1e-12);
  EXPECT_NEAR(fit(4.0), 0.30 + 0.35 / 4.0, 1e-12);
}

TEST(Cohesion, MohrCoulombIsTheWeightedLineInOneOverPStar) {
  // With noise and errors: equals the closed-form weighted line in u = 1/P* (Numerical Recipes
  // 15.2) to 1e-10, and lies within 3 sigma of the generating values.
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<DataPoint> points;
  double s = 0, su = 0, sy = 0, suu = 0, suy = 0;
  for (double p : kReducedPressures) {
    const double error = 0.005;
    const double y = mohr_coulomb_friction(p, kMuMc, kCohesion) + noise(rng);
    points.push_back({p, y, error});
    const double w = 1.0 / (error * error);
    const double u = 1.0 / p;
    s += w;
    su += w * u;
    sy += w * y;
    suu += w * u * u;
    suy += w * u * y;
  }
  const double d = s * suu - su * su;
  const MohrCoulombFit fit = fit_mohr_coulomb(points);
  EXPECT_NEAR(fit.mu_mc.value, (suu * sy - su * suy) / d, 1e-10);
  EXPECT_NEAR(fit.cohesion.value, (s * suy - su * sy) / d, 1e-10);
  EXPECT_NEAR(fit.mu_mc.standard_error, std::sqrt(suu / d), 1e-10);
  EXPECT_NEAR(fit.cohesion.standard_error, std::sqrt(s / d), 1e-10);
  EXPECT_NEAR(fit.mu_mc.value, kMuMc, 3.0 * fit.mu_mc.standard_error);
  EXPECT_NEAR(fit.cohesion.value, kCohesion, 3.0 * fit.cohesion.standard_error);
}

TEST(Cohesion, MohrCoulombRejectsNonPositivePressure) {
  const std::vector<DataPoint> points{{2.0, 0.4, std::nullopt}, {-1.0, 0.5, std::nullopt}};
  EXPECT_THROW(fit_mohr_coulomb(points), InputError);
}

TEST(Cohesion, RumpfHandComputed) {
  // C* = mu_d Z phi / pi = 0.3 * 6.2 * 0.6 / pi = 1.116 / pi.
  EXPECT_NEAR(rumpf_cohesion(0.3, kPaperCoordination, 0.6), 1.116 / kPi, 1e-15);
  // Relative uncertainties add in quadrature: 5 %, 2 %, 1 % -> sqrt(30) % = 5.477 %.
  const Estimate c =
      rumpf_cohesion(Estimate{0.3, 0.015}, Estimate{6.2, 0.124}, Estimate{0.6, 0.006});
  EXPECT_NEAR(c.value, 1.116 / kPi, 1e-15);
  EXPECT_NEAR(c.standard_error / c.value, std::sqrt(0.05 * 0.05 + 0.02 * 0.02 + 0.01 * 0.01),
              1e-12);
}

TEST(Cohesion, WetFrictionPredictionEq11) {
  // mu_w = mu_d (1 + Z phi / (pi P*)) = 0.3 (1 + 3.72 / (2 pi)) at P* = 2.
  EXPECT_NEAR(wet_friction_prediction(0.3, 6.2, 0.6, 2.0), 0.3 * (1 + 3.72 / (2 * kPi)), 1e-15);
  // Eq. 11 is Mohr-Coulomb with mu_MC = mu_d and C* from Rumpf.
  for (double p : {1.0, 2.0, 7.5})
    EXPECT_NEAR(wet_friction_prediction(0.3, 6.2, 0.6, p),
                mohr_coulomb_friction(p, 0.3, rumpf_cohesion(0.3, 6.2, 0.6)), 1e-15);
  // Dry limit: P* -> infinity gives mu_d.
  EXPECT_NEAR(wet_friction_prediction(0.3, 6.2, 0.6, 1e12), 0.3, 1e-12);
  EXPECT_THROW(wet_friction_prediction(0.3, 6.2, 0.6, 0.0), InputError);
}

TEST(Cohesion, WetFrictionUncertaintyMatchesFiniteDifferences) {
  // First-order propagation: sigma^2 = sum (d mu_w / d x_k)^2 sigma_k^2, derivatives checked by
  // central differences (step 1e-6, error ~1e-12).
  const Estimate mu{0.3, 0.01}, z{6.2, 0.2}, phi{0.6, 0.005};
  const double p_star = 3.0;
  const Estimate predicted = wet_friction_prediction(mu, z, phi, p_star);
  const double h = 1e-6;
  auto f = [&](double a, double b, double c) { return wet_friction_prediction(a, b, c, p_star); };
  const double d_mu = (f(0.3 + h, 6.2, 0.6) - f(0.3 - h, 6.2, 0.6)) / (2 * h);
  const double d_z = (f(0.3, 6.2 + h, 0.6) - f(0.3, 6.2 - h, 0.6)) / (2 * h);
  const double d_phi = (f(0.3, 6.2, 0.6 + h) - f(0.3, 6.2, 0.6 - h)) / (2 * h);
  const double expected =
      std::sqrt(std::pow(d_mu * 0.01, 2) + std::pow(d_z * 0.2, 2) + std::pow(d_phi * 0.005, 2));
  EXPECT_NEAR(predicted.value, f(0.3, 6.2, 0.6), 1e-15);
  EXPECT_NEAR(predicted.standard_error, expected, 1e-9);
}

}  // namespace
}  // namespace meniscus::rheology
