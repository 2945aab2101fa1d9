// The comparator: matching by material and P*, measured against interpolated, the arithmetic.
#include "meniscus/twin/comparator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "synthetic_points.hpp"

namespace meniscus::twin {
namespace {

using testing::KnownLaws;
using testing::point_on;

SteadyPoint experiment_at(double i, double p_star, double mu, double mu_err, double phi,
                          double phi_err) {
  SteadyPoint e;
  e.source = Source::kExperiment;
  e.owner_id = 7;
  e.block = "5";
  e.material = testing::wet_polystyrene();
  e.inertial_number = i;
  e.reduced_pressure = p_star;
  e.mu_eff = {mu, mu_err};
  e.solid_fraction = {phi, phi_err};
  e.steady_state_id = 11;
  return e;
}

TEST(Comparator, NearbySimulationIsMeasuredWithHandComputedNumbers) {
  const KnownLaws laws;
  std::vector<SteadyPoint> sims{point_on(laws, Source::kSimulation, 3, 0.011, 4.8, 0.004, 0.003),
                                point_on(laws, Source::kSimulation, 4, 0.05, 4.8)};
  sims[0].steady_state_id = 21;
  const SteadyPoint e = experiment_at(0.0114, 4.83, 0.316, 0.003, 0.6083, 0.004);
  const auto c = compare(e, sims);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->simulation_source, SimulationSource::kMeasured);
  EXPECT_EQ(c->job_ids, std::vector<std::uint64_t>{3});
  EXPECT_EQ(c->simulation_steady_state_id, 21);
  const double mu_sim = laws.mu(0.011);
  EXPECT_DOUBLE_EQ(c->delta_mu_eff.value, mu_sim - 0.316);
  EXPECT_DOUBLE_EQ(c->delta_mu_eff.standard_error, 0.005);  // sqrt(0.004^2 + 0.003^2)
  EXPECT_DOUBLE_EQ(c->z_mu_eff, (mu_sim - 0.316) / 0.005);
  EXPECT_DOUBLE_EQ(c->delta_solid_fraction.standard_error, 0.005);  // sqrt(0.003^2 + 0.004^2)
  EXPECT_EQ(c->agrees,
            std::abs(c->z_mu_eff) <= kAgreementSigma && std::abs(c->z_solid_fraction) <= 2);

  const v1::Comparison m = to_message(*c);
  EXPECT_EQ(m.simulation_source(), "measured");
  EXPECT_EQ(m.job_id(), 3u);
  EXPECT_EQ(m.run_id(), 7u);
  EXPECT_EQ(m.block(), "5");
  EXPECT_DOUBLE_EQ(m.experiment().mu_eff(), 0.316);
  EXPECT_DOUBLE_EQ(m.simulation().mu_eff(), mu_sim);
  EXPECT_DOUBLE_EQ(m.simulation().inertial_number(), 0.011);
  EXPECT_EQ(m.experiment_steady_state_id(), 11);
}

TEST(Comparator, OtherMaterialOrPressureOrDrynessIsIgnored) {
  const KnownLaws laws;
  const SteadyPoint e = experiment_at(0.01, 4.83, 0.3, 0.01, 0.61, 0.01);
  auto other_friction = point_on(laws, Source::kSimulation, 1, 0.01, 4.83);
  other_friction.material.friction = 0.3;
  auto other_liquid = point_on(laws, Source::kSimulation, 2, 0.01, 4.83);
  other_liquid.material.liquid_content = 0.05;
  auto other_diameter = point_on(laws, Source::kSimulation, 3, 0.01, 4.83);
  other_diameter.material.diameter_m = 0.001;
  const auto other_pressure = point_on(laws, Source::kSimulation, 4, 0.01, 10.0);
  const auto dry = point_on(laws, Source::kSimulation, 5, 0.01, std::nullopt);
  const std::vector<SteadyPoint> sims{other_friction, other_liquid, other_diameter, other_pressure,
                                      dry};
  EXPECT_FALSE(compare(e, sims));
  // Looser tolerances let the near ones in.
  MatchTolerances loose;
  loose.liquid_content_rel = 1.0;
  const auto c = compare(e, sims, loose);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->job_ids, std::vector<std::uint64_t>{2});
}

TEST(Comparator, BracketingSimulationsAreInterpolatedOnTheFittedLaws) {
  const KnownLaws laws;
  std::vector<SteadyPoint> sims;
  std::uint64_t id = 1;
  for (double i : {0.003, 0.01, 0.1, 0.3})
    sims.push_back(point_on(laws, Source::kSimulation, id++, i, 4.83, 0.004, 0.002));
  const double i = 0.034;
  const SteadyPoint e = experiment_at(i, 4.83, laws.mu(i) + 0.01, 0.005, laws.phi(i), 0.003);
  const auto c = compare(e, sims);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->simulation_source, SimulationSource::kInterpolated);
  EXPECT_EQ(c->method, "fitted laws");
  EXPECT_EQ(c->job_ids.size(), 4u);
  // Exact points from the laws: the fits recover them, so the interpolation is exact.
  EXPECT_NEAR(c->simulation_mu_eff.value, laws.mu(i), 1e-6);
  EXPECT_NEAR(c->simulation_solid_fraction.value, laws.phi(i), 1e-6);
  EXPECT_GT(c->simulation_mu_eff.standard_error, 0);
  EXPECT_LT(c->simulation_mu_eff.standard_error, 0.004);  // the law pools four simulations
  EXPECT_NEAR(c->delta_mu_eff.value, -0.01, 1e-6);
  EXPECT_EQ(to_message(*c).simulation_source(), "interpolated");
  EXPECT_EQ(to_message(*c).job_id(), 0u);
}

TEST(Comparator, NothingCoversAStateOutsideTheSimulations) {
  const KnownLaws laws;
  const std::vector<SteadyPoint> sims{point_on(laws, Source::kSimulation, 1, 0.01, 4.83),
                                      point_on(laws, Source::kSimulation, 2, 0.1, 4.83)};
  EXPECT_FALSE(compare(experiment_at(0.0001, 4.83, 0.28, 0.01, 0.61, 0.01), sims));
  EXPECT_FALSE(compare(experiment_at(0.5, 4.83, 0.5, 0.01, 0.55, 0.01), sims));
  // Too far apart to bracket with the default ratio (10 on each side).
  const std::vector<SteadyPoint> far{point_on(laws, Source::kSimulation, 1, 0.0001, 4.83),
                                     point_on(laws, Source::kSimulation, 2, 0.1, 4.83)};
  EXPECT_FALSE(compare(experiment_at(0.003, 4.83, 0.3, 0.01, 0.61, 0.01), far));
}

TEST(Comparator, ZeroErrorsGiveNanZUnlessEqual) {
  Comparison c;
  c.experiment.mu_eff = {0.3, 0};
  c.experiment.solid_fraction = {0.6, 0};
  c.simulation_mu_eff = {0.3, 0};
  c.simulation_solid_fraction = {0.61, 0};
  fill_differences(c);
  EXPECT_EQ(c.z_mu_eff, 0);
  EXPECT_TRUE(std::isnan(c.z_solid_fraction));
  EXPECT_FALSE(c.agrees);
}

// Hand numbers: the four parts 0.003 (experiment statistical), 0.004 (experiment systematic),
// 0.012 (simulation statistical), 0.0 (simulation bias) give sqrt(9 + 16 + 144) 1e-3 = 0.013.
TEST(Comparator, ZScoreCombinesAllFourPartsInQuadrature) {
  Comparison c;
  c.experiment.mu_eff = {0.30, 0.003};
  c.experiment.mu_eff_systematic = 0.004;
  c.simulation_mu_eff = {0.339, 0.012};
  c.experiment.solid_fraction = {0.60, 0.0001};
  c.experiment.solid_fraction_systematic = 0.0011;
  c.simulation_solid_fraction = {0.605, 0.002};
  c.simulation_solid_fraction_bias = 0.0055;
  fill_differences(c);
  EXPECT_NEAR(c.delta_mu_eff.standard_error, 0.013, 1e-15);
  EXPECT_NEAR(c.z_mu_eff, 3.0, 1e-12);
  EXPECT_EQ(c.dominant_mu_eff, UncertaintyPart::kSimulationStatistical);
  const double phi_error =
      std::sqrt(0.0001 * 0.0001 + 0.0011 * 0.0011 + 0.002 * 0.002 + 0.0055 * 0.0055);
  EXPECT_NEAR(c.delta_solid_fraction.standard_error, phi_error, 1e-15);
  EXPECT_NEAR(c.z_solid_fraction, 0.005 / phi_error, 1e-12);
  EXPECT_EQ(c.dominant_solid_fraction, UncertaintyPart::kSimulationBias);
  EXPECT_FALSE(c.agrees);  // |z_mu| = 3

  const v1::Comparison m = to_message(c);
  EXPECT_EQ(m.dominant_uncertainty_mu_eff(), "simulation statistical");
  EXPECT_EQ(m.dominant_uncertainty_solid_fraction(), "simulation bias");
  EXPECT_DOUBLE_EQ(m.experiment().mu_eff_systematic(), 0.004);
  EXPECT_DOUBLE_EQ(m.simulation().solid_fraction_systematic(), 0.0055);
}

// Each part in turn the largest: it is the one named, and z = delta / the quadrature sum.
TEST(Comparator, DominantUncertaintyIsTheLargestPart) {
  const struct {
    double exp_stat, exp_sys, sim_stat, sim_bias;
    UncertaintyPart dominant;
    const char* name;
  } cases[] = {
      {0.02, 0.001, 0.002, 0.003, UncertaintyPart::kExperimentStatistical,
       "experiment statistical"},
      {0.0001, 0.008, 0.002, 0.003, UncertaintyPart::kExperimentSystematic,
       "experiment systematic"},
      {0.0001, 0.001, 0.009, 0.003, UncertaintyPart::kSimulationStatistical,
       "simulation statistical"},
      {0.0001, 0.001, 0.002, 0.01, UncertaintyPart::kSimulationBias, "simulation bias"},
  };
  for (const auto& k : cases) {
    Comparison c;
    c.experiment.mu_eff = {0.40, k.exp_stat};
    c.experiment.mu_eff_systematic = k.exp_sys;
    c.simulation_mu_eff = {0.42, k.sim_stat};
    c.simulation_mu_eff_bias = k.sim_bias;
    c.experiment.solid_fraction = {0.6, 0.001};
    c.simulation_solid_fraction = {0.6, 0.001};
    fill_differences(c);
    const double error = std::sqrt(k.exp_stat * k.exp_stat + k.exp_sys * k.exp_sys +
                                   k.sim_stat * k.sim_stat + k.sim_bias * k.sim_bias);
    EXPECT_NEAR(c.z_mu_eff, 0.02 / error, 1e-12) << k.name;
    EXPECT_EQ(c.dominant_mu_eff, k.dominant) << k.name;
    EXPECT_EQ(to_message(c).dominant_uncertainty_mu_eff(), k.name);
  }
}

// Measured: the nearest run's bias; interpolated: the largest bias of the runs used.
TEST(Comparator, SimulationBiasFollowsTheRunsUsed) {
  const KnownLaws laws;
  std::vector<SteadyPoint> sims{point_on(laws, Source::kSimulation, 1, 0.005, 4.83),
                                point_on(laws, Source::kSimulation, 2, 0.05, 4.83)};
  sims[0].mu_eff_systematic = 0.009;
  sims[1].mu_eff_systematic = 0.002;
  sims[0].solid_fraction_systematic = 0.001;
  sims[1].solid_fraction_systematic = 0.006;
  const auto measured = compare(experiment_at(0.0051, 4.83, 0.3, 0.001, 0.6, 0.001), sims);
  ASSERT_TRUE(measured);
  EXPECT_EQ(measured->simulation_mu_eff_bias, 0.009);
  EXPECT_EQ(measured->simulation_solid_fraction_bias, 0.001);
  const auto interpolated = compare(experiment_at(0.015, 4.83, 0.3, 0.001, 0.6, 0.001), sims);
  ASSERT_TRUE(interpolated);
  EXPECT_EQ(interpolated->simulation_source, SimulationSource::kInterpolated);
  EXPECT_EQ(interpolated->simulation_mu_eff_bias, 0.009);
  EXPECT_EQ(interpolated->simulation_solid_fraction_bias, 0.006);
}

// finite_size / N, timestep f^2, stiffness / kappa in quadrature: the quick preset's 400 grains,
// f = 0.1 and kappa = 1e3 with the shipped phi terms 1.4, 0.05, 5 give
// sqrt(0.0035^2 + 0.0005^2 + 0.005^2) = 0.0061.
TEST(PredictedBias, TermsInQuadratureForTheConfigurationThatRan) {
  v1::ErrorTerms terms;
  terms.set_statistics(100);  // not a bias: left out
  terms.set_finite_size(1.4);
  terms.set_timestep(0.05);
  terms.set_stiffness(5);
  const double expected = std::sqrt(0.0035 * 0.0035 + 0.0005 * 0.0005 + 0.005 * 0.005);
  EXPECT_NEAR(predicted_bias(terms, 400, 0.1, 1e3), expected, 1e-15);
  EXPECT_NEAR(predicted_bias(terms, 400, 0.1, 1e3), 0.00612, 0.00001);

  v1::CostAndErrorModel model;
  *model.mutable_solid_fraction() = terms;
  model.mutable_mu_eff()->set_finite_size(3.5);
  v1::Summary summary;
  summary.set_particles(400);
  summary.set_timestep_fraction(0.1);
  summary.set_kappa(1e3);
  SteadyPoint point;
  add_predicted_bias(model, summary, point);
  EXPECT_NEAR(point.solid_fraction_systematic, expected, 1e-15);
  EXPECT_NEAR(point.mu_eff_systematic, 3.5 / 400, 1e-15);
}

}  // namespace
}  // namespace meniscus::twin
