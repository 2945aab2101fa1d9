// The calibration budget of an experiment, propagated by hand through Eq. 4, 5 and 8.
#include "meniscus/experiment/systematic_budget.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace meniscus::experiment {
namespace {

// The lab's cell (R_i = 21 mm, R_o = 45 mm), 100 g of grains, a 10 mm layer at sigma_n = 1 kPa.
struct HandCase {
  rheology::AnnularCell cell{0.021, 0.045};
  double mass_kg = 0.1;
  v1::SteadyState steady;
  HandCase() {
    steady.set_mu_eff(0.4);
    steady.set_solid_fraction(0.6);
    steady.set_normal_stress_pa(1000);
    steady.set_gap_m(0.01);
  }
};

// First-order propagation is linear in each source: the budget of one source alone gives its
// sensitivity times its error, which these checks compute by hand (to 1e-12 relative: only
// rounding separates the two).
constexpr double kTolerance = 1e-12;

CalibrationBudget nothing() {
  return {.torque_rel = 0, .normal_force_rel = 0, .gap_zero_m = 0, .radius_m = 0, .mass_rel = 0};
}

TEST(SystematicBudget, TorqueCalibrationScalesMuEffOnly) {
  HandCase h;
  auto budget = nothing();
  budget.torque_rel = 0.01;
  const auto u = propagate(budget, h.cell, h.mass_kg, h.steady);
  EXPECT_NEAR(u.mu_eff, 0.4 * 0.01, 0.004 * kTolerance);
  EXPECT_EQ(u.solid_fraction, 0);
}

TEST(SystematicBudget, ForceAndMassSplitByTheWeightsShareOfSigmaN) {
  HandCase h;
  // A = pi (0.045^2 - 0.021^2) = pi 0.001584 m^2 = 4.97628e-3 m^2; m g / 2 = 0.4905 N; the
  // normal stress 1000 Pa carries 4.97628 N, of which 0.4905 / 4.97628 = 9.857 % is the weight.
  const double area = std::numbers::pi * (0.045 * 0.045 - 0.021 * 0.021);
  const double weight_share = 0.1 * 9.81 / 2 / (1000 * area);
  EXPECT_NEAR(weight_share, 0.098567, 1e-6);
  auto budget = nothing();
  budget.normal_force_rel = 0.02;
  auto u = propagate(budget, h.cell, h.mass_kg, h.steady);
  EXPECT_NEAR(u.mu_eff, 0.4 * 0.02 * (1 - weight_share), 1e-15);
  budget = nothing();
  budget.mass_rel = 0.001;
  u = propagate(budget, h.cell, h.mass_kg, h.steady);
  EXPECT_NEAR(u.mu_eff, 0.4 * 0.001 * weight_share, 1e-16);
  EXPECT_NEAR(u.solid_fraction, 0.6 * 0.001, 0.0006 * kTolerance);  // phi is proportional to m
}

TEST(SystematicBudget, GapZeroIsRelativeToTheLayer) {
  HandCase h;
  auto budget = nothing();
  budget.gap_zero_m = 10e-6;  // 10 um on a 10 mm layer: 0.1 %
  const auto u = propagate(budget, h.cell, h.mass_kg, h.steady);
  EXPECT_NEAR(u.solid_fraction, 0.6 * 1e-3, 0.0006 * kTolerance);
  EXPECT_EQ(u.mu_eff, 0);
}

TEST(SystematicBudget, RadiiAgainstAFiniteDifference) {
  HandCase h;
  auto budget = nothing();
  budget.radius_m = 20e-6;
  const auto u = propagate(budget, h.cell, h.mass_kg, h.steady);
  // mu_eff ~ (R_o^2 - R_i^2) / (R_o^3 - R_i^3) at fixed T and F_n, phi ~ 1 / (R_o^2 - R_i^2):
  // central differences of their logarithms, each radius moved by 20 um, in quadrature.
  const auto ln_mu = [](double ri, double ro) {
    return std::log((ro * ro - ri * ri) / (ro * ro * ro - ri * ri * ri));
  };
  const auto ln_phi = [](double ri, double ro) { return -std::log(ro * ro - ri * ri); };
  const double d = 20e-6, ri = 0.021, ro = 0.045;
  const auto central = [&](auto f, double dri, double dro) {
    return (f(ri + dri, ro + dro) - f(ri - dri, ro - dro)) / 2;
  };
  // T and F_n are what the transducers read: the radii enter through the areas alone.
  const double mu_rel = std::hypot(central(ln_mu, d, 0), central(ln_mu, 0, d));
  const double phi_rel = std::hypot(central(ln_phi, d, 0), central(ln_phi, 0, d));
  // Central differences are exact to O(d^2) relative: (20 um / 21 mm)^2 ~ 1e-6.
  EXPECT_NEAR(u.mu_eff / 0.4, mu_rel, 1e-5 * mu_rel);
  EXPECT_NEAR(u.solid_fraction / 0.6, phi_rel, 1e-5 * phi_rel);
  // For the record: 20 um on these radii is 0.13 % of phi and 0.04 % of mu_eff.
  EXPECT_NEAR(phi_rel, 0.001254, 0.000001);
  EXPECT_NEAR(mu_rel, 0.000405, 0.000001);
}

TEST(SystematicBudget, DefaultsSumInQuadratureAndFilesOverrideThem) {
  HandCase h;
  v1::Cell cell;
  cell.set_inner_radius_m(0.021);
  cell.set_outer_radius_m(0.045);
  v1::Sample sample;
  sample.set_grain_mass_kg(0.1);
  const auto defaults = calibration_budget(cell, sample);
  EXPECT_EQ(defaults.torque_rel, 0.01);
  EXPECT_EQ(defaults.normal_force_rel, 0.02);
  EXPECT_EQ(defaults.gap_zero_m, 10e-6);
  EXPECT_EQ(defaults.radius_m, 20e-6);
  EXPECT_EQ(defaults.mass_rel, 0.001);

  // Each source alone, then all: the squares add.
  double mu_squares = 0, phi_squares = 0;
  for (int source = 0; source < 5; ++source) {
    auto one = nothing();
    if (source == 0) one.torque_rel = defaults.torque_rel;
    if (source == 1) one.normal_force_rel = defaults.normal_force_rel;
    if (source == 2) one.gap_zero_m = defaults.gap_zero_m;
    if (source == 3) one.radius_m = defaults.radius_m;
    if (source == 4) one.mass_rel = defaults.mass_rel;
    const auto u = propagate(one, h.cell, h.mass_kg, h.steady);
    mu_squares += u.mu_eff * u.mu_eff;
    phi_squares += u.solid_fraction * u.solid_fraction;
  }
  add_systematic_uncertainty(cell, sample, h.steady);
  EXPECT_NEAR(h.steady.mu_eff_systematic(), std::sqrt(mu_squares), 1e-15);
  EXPECT_NEAR(h.steady.solid_fraction_systematic(), std::sqrt(phi_squares), 1e-15);
  // About 2.1 % of mu_eff and 0.19 % of phi: phi's +-0.0011 is far above a gap's standard error.
  EXPECT_NEAR(h.steady.mu_eff_systematic() / 0.4, 0.02062, 0.00001);
  EXPECT_NEAR(h.steady.solid_fraction_systematic() / 0.6, 0.001890, 0.000001);

  cell.set_torque_calibration_rel(0.05);
  sample.set_mass_uncertainty_rel(0);
  const auto given = calibration_budget(cell, sample);
  EXPECT_EQ(given.torque_rel, 0.05);
  EXPECT_EQ(given.mass_rel, 0);
  EXPECT_EQ(given.normal_force_rel, 0.02);
}

}  // namespace
}  // namespace meniscus::experiment
