#include "meniscus/campaign/cohesion_table.hpp"

#include "meniscus/twin/report_data.hpp"

namespace meniscus::campaign {
namespace {

Estimate estimate_of(double value, const std::optional<double>& error) {
  return {value, error.value_or(0)};
}

Estimate mean_solid_fraction(const std::vector<QuasistaticPoint>& points) {
  std::vector<Estimate> values;
  for (const auto& p : points)
    if (p.solid_fraction) values.push_back(estimate_of(*p.solid_fraction, p.solid_fraction_err));
  return twin::mean_estimate(values);
}

}  // namespace

std::optional<Estimate> dry_friction(const ReportCells& cells) {
  const CampaignPoint* lowest = nullptr;
  for (const auto& series : cells.series)
    if (series.dry)
      for (const auto& p : series.points)
        if (lowest == nullptr || p.inertial_number < lowest->inertial_number) lowest = &p;
  if (lowest == nullptr) return std::nullopt;
  return estimate_of(lowest->mu_eff, lowest->mu_eff_err);
}

std::vector<CohesionRow> cohesion_table(const ReportCells& cells, const CohesionOptions& options) {
  const std::vector<CohesionFit> every_pressure = fit_cohesion(cells.points);
  const std::vector<CohesionFit> fits = fit_cohesion(cells.points, options.min_reduced_pressure);
  const std::optional<Estimate> dry = dry_friction(cells);
  std::vector<CohesionRow> rows;
  for (const CohesionFit& all : every_pressure) {
    CohesionRow row;
    row.liquid_content = all.liquid_content;
    row.quasistatic = all.points;
    for (const CohesionFit& fit : fits)
      if (fit.liquid_content == all.liquid_content) row.fit = fit;
    if (row.fit.points.empty()) {
      row.fit.liquid_content = all.liquid_content;
      row.fit.note = "every P* is below the minimum of the fit";
    }
    row.solid_fraction =
        mean_solid_fraction(row.fit.points.empty() ? row.quasistatic : row.fit.points);
    row.dry_friction = dry;
    if (!row.dry_friction && row.fit.fit) row.dry_friction = row.fit.fit->mu_mc;
    if (row.dry_friction)
      row.rumpf_cohesion = rheology::rumpf_cohesion(
          *row.dry_friction, Estimate{options.coordination, 0}, row.solid_fraction);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace meniscus::campaign
