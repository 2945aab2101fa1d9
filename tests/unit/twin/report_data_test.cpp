// The numbers behind the report's figures, with Eq. 9-11 against hand-computed values.
#include "meniscus/twin/report_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "synthetic_points.hpp"

namespace meniscus::twin {
namespace {

using testing::KnownLaws;
using testing::point_on;

const FigureData& figure(const std::vector<FigureData>& figures, const std::string& name) {
  const auto it = std::find_if(figures.begin(), figures.end(),
                               [&](const FigureData& f) { return f.name == name; });
  EXPECT_NE(it, figures.end()) << name;
  return *it;
}

const FigureSeries* series(const FigureData& f, const std::string& prefix) {
  for (const auto& s : f.series)
    if (s.label.rfind(prefix, 0) == 0) return &s;
  return nullptr;
}

// mu_0(P*) = mu_MC + C* / P* with mu_MC = 0.25, C* = 0.3; phi_0 = 0.6; dry mu_d = 0.25.
constexpr double kMuMc = 0.25, kCohesion = 0.3, kPhi = 0.6;

std::vector<SteadyPoint> quasistatic_experiments() {
  std::vector<SteadyPoint> points;
  std::uint64_t id = 1;
  for (double p_star : {2.0, 4.0, 8.0}) {
    for (double i : {1e-4, 1e-3}) {
      SteadyPoint p = point_on(KnownLaws{}, Source::kExperiment, id++, i, p_star, 0.01, 0.002);
      p.mu_eff.value = kMuMc + kCohesion / p_star;
      p.solid_fraction.value = kPhi;
      points.push_back(p);
    }
  }
  SteadyPoint dry = point_on(KnownLaws{}, Source::kExperiment, id++, 1e-3, std::nullopt);
  dry.mu_eff = {kMuMc, 0.01};
  points.push_back(dry);
  return points;
}

TEST(ReportData, MohrCoulombAndRumpfFromQuasistaticPoints) {
  const auto figures = report_figures(quasistatic_experiments(), {}, {});
  const FigureData& mohr = figure(figures, "quasistatic_friction_vs_inverse_reduced_pressure");
  const FigureSeries* points = series(mohr, "experiment eps = 0.03");
  ASSERT_NE(points, nullptr);
  ASSERT_EQ(points->x.size(), 3u);
  EXPECT_DOUBLE_EQ(points->x[0], 1.0 / 2.0);  // in the order of P*: 2, 4, 8
  EXPECT_NEAR(points->y[0], 0.25 + 0.3 / 2.0, 1e-12);
  const FigureSeries* line = series(mohr, "experiment Mohr-Coulomb");
  ASSERT_NE(line, nullptr);
  EXPECT_NEAR(line->y.front(), kMuMc, 1e-9);  // at 1/P* = 0

  const FigureData& cohesion = figure(figures, "cohesion_vs_liquid_content");
  const FigureSeries* fitted = series(cohesion, "C* (Mohr-Coulomb fit)");
  ASSERT_NE(fitted, nullptr);
  EXPECT_NEAR(fitted->y.front(), kCohesion, 1e-9);
  const FigureSeries* rumpf = series(cohesion, "Rumpf");
  ASSERT_NE(rumpf, nullptr);
  // Eq. 10 by hand: 0.25 * 6.2 * 0.6 / pi = 0.296028...
  EXPECT_NEAR(rumpf->y.front(), 0.2960282, 1e-6);
}

TEST(ReportData, EffectiveStressPredictionByHand) {
  // Dry mu_d = 0.25 at I = 1e-3; a wet point at P* = 5, phi = 0.6:
  // Eq. 11: 0.25 (1 + 6.2 * 0.6 / (5 pi)) = 0.309206...
  SteadyPoint dry = point_on(KnownLaws{}, Source::kSimulation, 1, 1e-3, std::nullopt);
  dry.mu_eff = {0.25, 0.005};
  SteadyPoint wet = point_on(KnownLaws{}, Source::kExperiment, 2, 1e-3, 5.0);
  wet.mu_eff = {0.32, 0.005};
  wet.solid_fraction = {0.6, 0.002};
  const std::vector<SteadyPoint> experiments{wet}, simulations{dry};
  const auto figures = report_figures(experiments, simulations, {});
  const FigureSeries* predicted =
      series(figure(figures, "predicted_vs_measured_friction"), "effective stress");
  ASSERT_NE(predicted, nullptr);
  ASSERT_EQ(predicted->x.size(), 1u);
  EXPECT_DOUBLE_EQ(predicted->x[0], 0.32);
  EXPECT_NEAR(predicted->y[0], 0.3092064, 1e-6);
}

TEST(ReportData, RheologyCurvesPerReducedPressure) {
  const KnownLaws laws;
  std::vector<SteadyPoint> experiments, simulations;
  std::uint64_t id = 1;
  for (double p_star : {4.83, 20.0}) {
    for (double i : {1e-3, 1e-2, 3e-2, 1e-1}) {
      experiments.push_back(point_on(laws, Source::kExperiment, id, i, p_star));
      simulations.push_back(point_on(laws, Source::kSimulation, id++, i * 1.05, p_star * 1.02));
    }
  }
  const auto figures = report_figures(experiments, simulations, {});
  const FigureData& mu = figure(figures, "mu_eff_vs_inertial_number");
  EXPECT_TRUE(mu.log_x);
  EXPECT_EQ(mu.series.size(), 4u);  // experiment and simulation at each P*
  const FigureSeries* exp = series(mu, "experiment P* = 4.83");
  ASSERT_NE(exp, nullptr);
  EXPECT_EQ(exp->x.size(), 4u);
  // Simulations within 10 % of an experiment's P* share its group (and label).
  const FigureSeries* sim = series(mu, "simulation P* = 4.83");
  ASSERT_NE(sim, nullptr);
  EXPECT_TRUE(sim->line);
  EXPECT_NEAR(sim->y.front(), laws.mu(sim->x.front()), 1e-6);  // the fitted law
  EXPECT_FALSE(figure(figures, "solid_fraction_vs_inertial_number").empty());
}

TEST(ReportData, NoDataGivesEveryFigureEmpty) {
  const auto figures = report_figures({}, {}, {});
  EXPECT_EQ(figures.size(), 5u);
  for (const auto& f : figures) EXPECT_TRUE(f.empty()) << f.name;
}

}  // namespace
}  // namespace meniscus::twin
