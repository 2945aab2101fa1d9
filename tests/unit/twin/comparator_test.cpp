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

}  // namespace
}  // namespace meniscus::twin
