// The numbers of `meniscus campaign report` from a hand-built campaign (campaign_status.hpp):
// Fig. 6 series, the Eq. 9 fit and Rumpf's C* (Eq. 10) against hand-computed values, and the
// stored experiments that match the campaign's material.
#include "meniscus/campaign/campaign_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "campaign_status_fixture.hpp"

namespace meniscus::campaign {
namespace {

using testing::campaign_cell;
using testing::CellValues;
using testing::example_experiments;
using testing::example_status;

const twin::FigureData& figure(const CampaignReport& report, const std::string& name) {
  for (const auto& f : report.figures)
    if (f.name == name) return f;
  ADD_FAILURE() << "no figure " << name;
  return report.figures.front();
}

const twin::FigureSeries* series(const twin::FigureData& f, const std::string& label) {
  for (const auto& s : f.series)
    if (s.label == label) return &s;
  return nullptr;
}

v1::CampaignStatus status_of(const std::vector<v1::CampaignCell>& cells) {
  v1::CampaignStatus status;
  for (const auto& cell : cells) *status.add_cells() = cell;
  return status;
}

TEST(CampaignReport, DoneCellsFormOneSeriesPerPressureAndTheOthersAreCounted) {
  const ReportCells cells = report_cells(example_status());
  EXPECT_EQ(cells.points.size(), 8u);
  EXPECT_EQ(cells.left_out_count(), 4u);
  EXPECT_EQ(cells.left_out.at("running"), 1u);
  EXPECT_EQ(cells.left_out.at("cancelled"), 1u);
  ASSERT_EQ(cells.series.size(), 4u);  // P* = 1, 2, 4 (grid order), then dry
  EXPECT_EQ(cells.series[1].label, "P* = 2, liquid content = 0.03");
  EXPECT_FALSE(cells.series[1].dry);
  EXPECT_EQ(cells.series[1].reduced_pressure, 2.0);
  EXPECT_EQ(cells.series[3].label, "P* = dry");
  EXPECT_TRUE(cells.series[3].dry);
  EXPECT_FALSE(cells.series[3].liquid_content);
  // The measured I when the cell reports one, the grid's otherwise.
  EXPECT_DOUBLE_EQ(cells.series[1].points[0].inertial_number, 0.0012);
  EXPECT_DOUBLE_EQ(cells.series[1].points[1].inertial_number, 0.01);
}

TEST(CampaignReport, OneMissingErrorDropsThatQuantitysErrorsForEveryCell) {
  v1::CampaignStatus status = example_status();
  status.mutable_cells(0)->clear_mu_eff_err();
  const ReportCells cells = report_cells(status);
  for (const auto& p : cells.points) {
    EXPECT_FALSE(p.mu_eff_err);
    EXPECT_TRUE(p.solid_fraction_err);
  }
}

TEST(CampaignReport, CohesionTableByHand) {
  const CampaignReport report = campaign_report(example_status(), {});
  ASSERT_EQ(report.cohesion.size(), 1u);
  const CohesionRow& row = report.cohesion[0];
  EXPECT_DOUBLE_EQ(row.liquid_content, 0.03);
  EXPECT_EQ(row.quasistatic.size(), 3u);  // the lowest I of P* = 1, 2, 4
  ASSERT_EQ(row.fit.points.size(), 2u);   // P* >= 2
  ASSERT_TRUE(row.fit.fit);
  // Two exact points, u = 1/P* = 0.5 and 0.25, each +-0.01: mu_MC = 0.25, C* = 0.3.
  // Weighted line through equal errors s: var(C*) = s^2 / sum (u - mean u)^2
  //   = 1e-4 / (2 x 0.125^2) = 0.0032 -> 0.0565685; var(mu_MC) = s^2 (1/n + mean u^2 / Suu)
  //   = 1e-4 (0.5 + 0.140625 / 0.03125) = 5e-4 -> 0.0223607.
  EXPECT_NEAR(row.fit.fit->mu_mc.value, 0.25, 1e-12);
  EXPECT_NEAR(row.fit.fit->cohesion.value, 0.3, 1e-12);
  EXPECT_NEAR(row.fit.fit->mu_mc.standard_error, 0.0223607, 1e-7);
  EXPECT_NEAR(row.fit.fit->cohesion.standard_error, 0.0565685, 1e-7);
  // phi of the fitted cells, 0.60 and 0.62 each +-0.002: 0.61 +- 0.002 / sqrt(2) = 0.0014142.
  EXPECT_NEAR(row.solid_fraction.value, 0.61, 1e-12);
  EXPECT_NEAR(row.solid_fraction.standard_error, 0.0014142, 1e-7);
  // mu_d: the dry cells' lowest I, 0.28 +- 0.005.
  ASSERT_TRUE(row.dry_friction);
  EXPECT_DOUBLE_EQ(row.dry_friction->value, 0.28);
  // Eq. 10: 0.28 x 6.2 x 0.61 / pi = 1.05896 / pi = 0.3370774; its error from mu_d
  // (6.2 x 0.61 / pi x 0.005 = 0.0060192) and phi (0.28 x 6.2 / pi x 0.0014142 = 0.0007815)
  // in quadrature: 0.0060698.
  ASSERT_TRUE(row.rumpf_cohesion);
  EXPECT_NEAR(row.rumpf_cohesion->value, 0.3370774, 1e-7);
  EXPECT_NEAR(row.rumpf_cohesion->standard_error, 0.0060698, 1e-7);
}

TEST(CampaignReport, WithoutDryCellsRumpfTakesTheFittedMohrCoulombFriction) {
  // Liquid content 0.03, mu_0 = 0.2 + 0.5 / P* at P* = 2 and 5 (0.45 and 0.30), phi 0.6.
  const CampaignReport report =
      campaign_report(status_of({campaign_cell(2.0, 0.001, "done", CellValues{0.45, 0.01, 0.6}),
                                 campaign_cell(5.0, 0.001, "done", CellValues{0.30, 0.01, 0.6})}),
                      {});
  ASSERT_EQ(report.cohesion.size(), 1u);
  const CohesionRow& row = report.cohesion[0];
  ASSERT_TRUE(row.fit.fit);
  EXPECT_NEAR(row.fit.fit->cohesion.value, 0.5, 1e-12);
  ASSERT_TRUE(row.dry_friction);
  EXPECT_NEAR(row.dry_friction->value, 0.2, 1e-12);
  // 0.2 x 6.2 x 0.6 / pi = 0.744 / pi = 0.2368226.
  EXPECT_NEAR(row.rumpf_cohesion->value, 0.2368226, 1e-7);
}

TEST(CampaignReport, OnePressureGivesNoFitButStillItsPoint) {
  const CampaignReport report = campaign_report(
      status_of({campaign_cell(2.0, 0.001, "done", CellValues{0.45, 0.01, 0.6})}), {});
  ASSERT_EQ(report.cohesion.size(), 1u);
  EXPECT_FALSE(report.cohesion[0].fit.fit);
  EXPECT_FALSE(report.cohesion[0].fit.note.empty());
  EXPECT_FALSE(report.cohesion[0].rumpf_cohesion);  // no dry cells and no mu_MC
  const auto* points = series(figure(report, "fig8"), "simulation liquid content = 0.03");
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(points->x.size(), 1u);
}

TEST(CampaignReport, FiguresHoldTheCellsFitsAndRumpf) {
  const CampaignReport report = campaign_report(example_status(), {});
  ASSERT_EQ(report.figures.size(), 4u);

  const twin::FigureData& fig6a = figure(report, "fig6a");
  EXPECT_TRUE(fig6a.log_x);
  const auto* p2 = series(fig6a, "simulation P* = 2, liquid content = 0.03");
  ASSERT_NE(p2, nullptr);
  EXPECT_EQ(p2->x, (std::vector<double>{0.0012, 0.01}));
  EXPECT_EQ(p2->y, (std::vector<double>{0.40, 0.50}));
  EXPECT_EQ(p2->y_err, (std::vector<double>{0.01, 0.01}));
  const auto* dry_phi = series(figure(report, "fig6b"), "simulation P* = dry");
  ASSERT_NE(dry_phi, nullptr);
  EXPECT_EQ(dry_phi->y, (std::vector<double>{0.63, 0.62}));

  const twin::FigureData& fig8 = figure(report, "fig8");
  const auto* mu_0 = series(fig8, "simulation liquid content = 0.03");
  ASSERT_NE(mu_0, nullptr);
  EXPECT_EQ(mu_0->x, (std::vector<double>{1.0, 0.5, 0.25}));  // 1/P* by ascending P*
  EXPECT_EQ(mu_0->y, (std::vector<double>{0.65, 0.40, 0.325}));
  const auto* line = series(fig8, "Eq. 9 fit, liquid content = 0.03");
  ASSERT_NE(line, nullptr);
  EXPECT_TRUE(line->line);
  // From 1/P* = 0 (mu_MC = 0.25) to 1.1 x the largest 1/P* (1): 0.25 + 0.3 x 1.1 = 0.58.
  EXPECT_NEAR(line->x.front(), 0.0, 1e-15);
  EXPECT_NEAR(line->y.front(), 0.25, 1e-12);
  EXPECT_NEAR(line->x.back(), 1.1, 1e-12);
  EXPECT_NEAR(line->y.back(), 0.58, 1e-12);

  const twin::FigureData& fig9 = figure(report, "fig9");
  const auto* fitted = series(fig9, "C* (Eq. 9 fit)");
  ASSERT_NE(fitted, nullptr);
  EXPECT_EQ(fitted->x, (std::vector<double>{0.03}));
  EXPECT_NEAR(fitted->y[0], 0.3, 1e-12);
  EXPECT_NEAR(fitted->y_err[0], 0.0565685, 1e-7);
  const auto* rumpf = series(fig9, "Rumpf mu_d Z phi / pi (Eq. 10)");
  ASSERT_NE(rumpf, nullptr);
  EXPECT_NEAR(rumpf->y[0], 0.3370774, 1e-7);
}

TEST(CampaignReport, ExperimentsOfTheSameMaterialAreOverlaid) {
  const auto experiments = example_experiments();
  const CampaignReport report = campaign_report(example_status(), experiments);
  // Liquid content 0.031 is within 10 % of 0.03 and P* 2.1, 1.95 within 10 % of 2; the dry one
  // has no liquid. P* 2.5 and liquid content 0.04 are too far.
  EXPECT_EQ(report.experiment_points, 3u);
  const twin::FigureData& fig6a = figure(report, "fig6a");
  const auto* p2 = series(fig6a, "experiment P* = 2, liquid content = 0.03");
  ASSERT_NE(p2, nullptr);
  EXPECT_EQ(p2->x, (std::vector<double>{0.002, 0.02}));
  EXPECT_EQ(p2->y, (std::vector<double>{0.42, 0.52}));
  const auto* dry = series(fig6a, "experiment P* = dry");
  ASSERT_NE(dry, nullptr);
  EXPECT_EQ(dry->y, (std::vector<double>{0.27}));
  EXPECT_EQ(series(fig6a, "experiment P* = 1, liquid content = 0.03"), nullptr);
  EXPECT_EQ(series(fig6a, "experiment P* = 4, liquid content = 0.03"), nullptr);
  // Fig. 8: the lowest-I experiment of the P* = 2 series, at its own P*.
  const auto* mu_0 = series(figure(report, "fig8"), "experiment liquid content = 0.03");
  ASSERT_NE(mu_0, nullptr);
  ASSERT_EQ(mu_0->x.size(), 1u);
  EXPECT_DOUBLE_EQ(mu_0->x[0], 1.0 / 2.1);
  EXPECT_DOUBLE_EQ(mu_0->y[0], 0.42);
}

TEST(CampaignReport, NoDoneCellIsAnEmptyReport) {
  // The second is done but without values.
  const CampaignReport report = campaign_report(
      status_of({campaign_cell(2.0, 0.001, "queued"), campaign_cell(2.0, 0.01, "done")}), {});
  EXPECT_TRUE(report.cells.points.empty());
  EXPECT_EQ(report.cells.left_out_count(), 2u);
  EXPECT_EQ(report.cells.left_out.at("done"), 1u);
  EXPECT_TRUE(report.cohesion.empty());
  for (const auto& f : report.figures) EXPECT_TRUE(f.empty()) << f.name;
}

}  // namespace
}  // namespace meniscus::campaign
