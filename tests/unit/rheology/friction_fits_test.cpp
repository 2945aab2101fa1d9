// mu(I) and phi(I) fits recover the parameters of the law that generated the points: exactly
// (1e-8) without noise, within 3 stated uncertainties with noise, and with honest uncertainties
// (pull spread ~1) over many noisy realisations.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <random>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/fits.hpp"

namespace meniscus::rheology {
namespace {

// Inertial numbers log-spaced over [1e-4, 1] (the seed paper spans ~1e-4..1e-1; the wider range
// lets the Jop fit see its saturation).
std::vector<double> inertial_numbers(int count = 25) {
  std::vector<double> values;
  for (int k = 0; k < count; ++k) values.push_back(1e-4 * std::pow(1e4, k / (count - 1.0)));
  return values;
}

std::vector<DataPoint> sample_law(const std::function<double(double)>& law, double noise_sd,
                                  std::mt19937_64* rng, bool with_errors = true) {
  std::vector<DataPoint> points;
  std::normal_distribution<double> noise(0.0, noise_sd);
  for (double i : inertial_numbers()) {
    const double y = law(i) + (rng ? noise(*rng) : 0.0);
    points.push_back({i, y, with_errors ? std::optional<double>(noise_sd) : std::nullopt});
  }
  return points;
}

// A fitted parameter and the value of the law that generated the points.
struct Parameter {
  Estimate estimate;
  double truth;
  const char* name;
};

// Each parameter within 3 of its stated uncertainties of the truth, and an uncertainty stated.
void expect_within_three_sigma(std::initializer_list<Parameter> parameters) {
  for (const Parameter& p : parameters) {
    EXPECT_NEAR(p.estimate.value, p.truth, 3.0 * p.estimate.standard_error) << p.name;
    EXPECT_GT(p.estimate.standard_error, 0.0) << p.name;
  }
}

// Generating laws (values typical of the seed paper's wet polystyrene at P* ~ 5).
constexpr double kMu0 = 0.28, kMu2 = 0.62, kI0 = 0.05;
constexpr double kPowerCoefficient = 0.6, kPowerExponent = 0.7;
constexpr double kPhi0 = 0.612, kPhiCoefficient = 0.25, kPhiExponent = 0.8;

double jop_law(double i) {
  return jop_friction(i, kMu0, kMu2, kI0);
}
double power_law(double i) {
  return power_law_friction(i, kMu0, kPowerCoefficient, kPowerExponent);
}
double phi_law(double i) {
  return solid_fraction_law(i, kPhi0, kPhiCoefficient, kPhiExponent);
}

TEST(FrictionFits, LawsAtHandComputedPoints) {
  // Jop at I = I_0 is the midpoint; power law and phi law at I = 1 add the coefficient.
  EXPECT_NEAR(jop_friction(kI0, kMu0, kMu2, kI0), 0.5 * (kMu0 + kMu2), 1e-15);
  EXPECT_NEAR(power_law_friction(1.0, kMu0, kPowerCoefficient, kPowerExponent), 0.88, 1e-15);
  EXPECT_NEAR(solid_fraction_law(1.0, kPhi0, kPhiCoefficient, kPhiExponent), 0.362, 1e-15);
  // 0.28 + 0.6 * 0.01^0.7 = 0.28 + 0.6 * 0.039811 = 0.3038865
  EXPECT_NEAR(power_law_friction(0.01, kMu0, kPowerCoefficient, kPowerExponent),
              0.28 + 0.6 * std::pow(10.0, -1.4), 1e-15);
}

TEST(FrictionFits, JopRecoveredExactlyWithoutNoise) {
  for (bool with_errors : {true, false}) {
    const JopFrictionFit fit = fit_jop_friction(sample_law(jop_law, 0.003, nullptr, with_errors));
    EXPECT_TRUE(fit.details.converged);
    EXPECT_NEAR(fit.mu_0.value, kMu0, 1e-8 * kMu0);
    EXPECT_NEAR(fit.mu_2.value, kMu2, 1e-8 * kMu2);
    EXPECT_NEAR(fit.inertial_number_0.value, kI0, 1e-8 * kI0);
    EXPECT_NEAR(fit(0.01), jop_law(0.01), 1e-10);
  }
}

TEST(FrictionFits, JopWithNoiseWithinThreeSigma) {
  std::mt19937_64 rng(1);
  const JopFrictionFit fit = fit_jop_friction(sample_law(jop_law, 0.003, &rng));
  EXPECT_TRUE(fit.details.converged);
  expect_within_three_sigma(
      {{fit.mu_0, kMu0, "mu_0"}, {fit.mu_2, kMu2, "mu_2"}, {fit.inertial_number_0, kI0, "I_0"}});
  // chi^2 / dof = 1 +- 3 sqrt(2 / 22).
  EXPECT_EQ(fit.details.degrees_of_freedom, 22u);
  EXPECT_NEAR(fit.details.reduced_chi_square, 1.0, 3.0 * std::sqrt(2.0 / 22.0));
}

TEST(FrictionFits, JopUncertaintiesAreHonest) {
  // Over 200 realisations the pulls (estimate - truth) / stated error of each parameter have
  // sd 1: estimated to +-5 %, nonlinear fit: 20 % band.
  constexpr int realisations = 200;
  const double truth[3] = {kMu0, kMu2, kI0};
  double sum[3] = {}, squares[3] = {};
  std::mt19937_64 rng(2024);
  for (int k = 0; k < realisations; ++k) {
    const JopFrictionFit fit = fit_jop_friction(sample_law(jop_law, 0.003, &rng));
    ASSERT_TRUE(fit.details.converged);
    const Estimate estimates[3] = {fit.mu_0, fit.mu_2, fit.inertial_number_0};
    for (int j = 0; j < 3; ++j) {
      const double pull = (estimates[j].value - truth[j]) / estimates[j].standard_error;
      sum[j] += pull;
      squares[j] += pull * pull;
    }
  }
  for (int j = 0; j < 3; ++j) {
    const double mean = sum[j] / realisations;
    EXPECT_NEAR(mean, 0.0, 0.25) << "parameter " << j;
    EXPECT_NEAR(std::sqrt(squares[j] / realisations - mean * mean), 1.0, 0.2) << "parameter " << j;
  }
}

TEST(FrictionFits, PowerLawRecoveredExactlyAndWithNoise) {
  const PowerLawFrictionFit exact = fit_power_law_friction(sample_law(power_law, 0.003, nullptr));
  EXPECT_NEAR(exact.mu_0.value, kMu0, 1e-8 * kMu0);
  EXPECT_NEAR(exact.coefficient.value, kPowerCoefficient, 1e-8 * kPowerCoefficient);
  EXPECT_NEAR(exact.exponent.value, kPowerExponent, 1e-8 * kPowerExponent);

  std::mt19937_64 rng(5);
  const PowerLawFrictionFit noisy = fit_power_law_friction(sample_law(power_law, 0.003, &rng));
  EXPECT_TRUE(noisy.details.converged);
  expect_within_three_sigma({{noisy.mu_0, kMu0, "mu_0"},
                             {noisy.coefficient, kPowerCoefficient, "c"},
                             {noisy.exponent, kPowerExponent, "alpha"}});
}

TEST(FrictionFits, SolidFractionRecoveredExactlyAndWithNoise) {
  const SolidFractionFit exact = fit_solid_fraction(sample_law(phi_law, 0.001, nullptr, false));
  EXPECT_NEAR(exact.phi_0.value, kPhi0, 1e-8 * kPhi0);
  EXPECT_NEAR(exact.coefficient.value, kPhiCoefficient, 1e-8 * kPhiCoefficient);
  EXPECT_NEAR(exact.exponent.value, kPhiExponent, 1e-8 * kPhiExponent);

  // Without errors given the uncertainties come from the scatter (covariance * chi^2 / dof).
  std::mt19937_64 rng(8);
  const SolidFractionFit noisy = fit_solid_fraction(sample_law(phi_law, 0.001, &rng, false));
  EXPECT_FALSE(noisy.details.errors_given);
  expect_within_three_sigma({{noisy.phi_0, kPhi0, "phi_0"},
                             {noisy.coefficient, kPhiCoefficient, "c_phi"},
                             {noisy.exponent, kPhiExponent, "beta"}});
  // The scatter-based chi^2 / dof estimates the noise variance: 1e-6 within 3 sqrt(2 / 22).
  EXPECT_NEAR(noisy.details.reduced_chi_square / 1e-6, 1.0, 3.0 * std::sqrt(2.0 / 22.0));
}

TEST(FrictionFits, RejectInvalidPoints) {
  std::vector<DataPoint> points = sample_law(jop_law, 0.003, nullptr);
  points[4].x = 0.0;
  try {
    fit_jop_friction(points);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "points[4].x");
  }
  const std::vector<DataPoint> two{{0.01, 0.3, std::nullopt}, {0.1, 0.4, std::nullopt}};
  EXPECT_THROW(fit_power_law_friction(two), InputError);
  EXPECT_THROW(fit_solid_fraction(two), InputError);
  EXPECT_THROW(fit_jop_friction(two), InputError);
}

}  // namespace
}  // namespace meniscus::rheology
