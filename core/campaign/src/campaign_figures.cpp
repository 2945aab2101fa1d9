#include "meniscus/campaign/campaign_figures.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "meniscus/campaign/grid.hpp"

namespace meniscus::campaign {
namespace {

using google::protobuf::Struct;
using twin::FigureData;
using twin::FigureSeries;

std::optional<double> reduced_pressure_of(const v1::SteadyStateRecord& experiment) {
  if (!experiment.values().has_reduced_pressure()) return std::nullopt;
  return experiment.values().reduced_pressure();
}

bool describes(const CellSeries& series, const v1::SteadyStateRecord& experiment,
               const twin::MatchTolerances& tolerances) {
  if (!series.dry && (!series.reduced_pressure || !series.liquid_content)) return false;
  return twin::same_liquid_content(experiment.liquid_content(), series.liquid_content.value_or(0),
                                   tolerances) &&
         twin::same_reduced_pressure(reduced_pressure_of(experiment), series.reduced_pressure,
                                     tolerances);
}

std::string with_label(const std::string& who, const std::string& label) {
  return label.empty() ? who : who + " " + label;
}

// "liquid content = 0.03", as the cells' labels say it.
std::string liquid_content_label(double liquid_content) {
  Struct grid;
  (*grid.mutable_fields())[kLiquidContent].set_number_value(liquid_content);
  return cell_label(grid);
}

FigureData figure_of(std::string name, std::string title, std::string x_label, std::string y_label,
                     bool log_x) {
  return {std::move(name), std::move(title), std::move(x_label), std::move(y_label), log_x, {}};
}

void add_point(FigureSeries& series, double x, double y, double y_err) {
  series.x.push_back(x);
  series.y.push_back(y);
  series.y_err.push_back(y_err);
}

void add_if_any(FigureData& figure, FigureSeries series) {
  if (!series.x.empty()) figure.series.push_back(std::move(series));
}

void add_rheology_figures(const ReportCells& cells, const ExperimentMatches& experiments,
                          std::vector<FigureData>& figures) {
  FigureData friction = figure_of(
      "fig6a", "Effective friction against inertial number per P* (Fig. 6a)", "I", "mu_eff", true);
  FigureData solid_fraction = figure_of(
      "fig6b", "Solid fraction against inertial number per P* (Fig. 6b)", "I", "phi", true);
  for (std::size_t s = 0; s < cells.series.size(); ++s) {
    const CellSeries& series = cells.series[s];
    FigureSeries mu{with_label("simulation", series.label), false, {}, {}, {}};
    FigureSeries phi = mu;
    for (const auto& p : series.points) {
      add_point(mu, p.inertial_number, p.mu_eff, p.mu_eff_err.value_or(0));
      add_point(phi, p.inertial_number, p.solid_fraction.value_or(0),
                p.solid_fraction_err.value_or(0));
    }
    add_if_any(friction, mu);
    add_if_any(solid_fraction, phi);

    std::vector<const v1::SteadyStateRecord*> matched = experiments[s];
    std::sort(matched.begin(), matched.end(), [](const auto* a, const auto* b) {
      return a->values().inertial_number() < b->values().inertial_number();
    });
    FigureSeries mu_exp{with_label("experiment", series.label), false, {}, {}, {}};
    FigureSeries phi_exp = mu_exp;
    for (const auto* e : matched) {
      const v1::SteadyValues& v = e->values();
      add_point(mu_exp, v.inertial_number(), v.mu_eff(), v.mu_eff_err());
      add_point(phi_exp, v.inertial_number(), v.solid_fraction(), v.solid_fraction_err());
    }
    add_if_any(friction, mu_exp);
    add_if_any(solid_fraction, phi_exp);
  }
  figures.push_back(std::move(friction));
  figures.push_back(std::move(solid_fraction));
}

// Per liquid content, the lowest-I experiment of each wet series that has experiments.
std::vector<FigureSeries> quasistatic_experiments(const ReportCells& cells,
                                                  const ExperimentMatches& experiments) {
  std::vector<std::pair<double, FigureSeries>> by_liquid;
  for (std::size_t s = 0; s < cells.series.size(); ++s) {
    const auto& matched = experiments[s];
    const std::optional<double> liquid_content = cells.series[s].liquid_content;
    if (cells.series[s].dry || matched.empty() || !liquid_content) continue;
    const auto* lowest = *std::min_element(matched.begin(), matched.end(), [](auto* a, auto* b) {
      return a->values().inertial_number() < b->values().inertial_number();
    });
    auto it = std::find_if(by_liquid.begin(), by_liquid.end(),
                           [&](const auto& entry) { return entry.first == *liquid_content; });
    if (it == by_liquid.end()) {
      by_liquid.push_back(
          {*liquid_content,
           {"experiment " + liquid_content_label(*liquid_content), false, {}, {}, {}}});
      it = std::prev(by_liquid.end());
    }
    const v1::SteadyValues& v = lowest->values();
    add_point(it->second, 1.0 / v.reduced_pressure(), v.mu_eff(), v.mu_eff_err());
  }
  std::vector<FigureSeries> series;
  for (auto& [liquid_content, s] : by_liquid) series.push_back(std::move(s));
  return series;
}

void add_cohesion_figures(const ReportCells& cells, std::span<const CohesionRow> cohesion,
                          const ExperimentMatches& experiments, int line_points,
                          std::vector<FigureData>& figures) {
  FigureData mohr =
      figure_of("fig8", "Quasistatic friction mu*_0 against 1/P* with Mohr-Coulomb (Fig. 8: Eq. 9)",
                "1/P*", "mu*_0", false);
  FigureData rumpf = figure_of(
      "fig9", "Dimensionless cohesion C* against liquid content with Rumpf (Fig. 9: Eq. 10)",
      "liquid content", "C*", false);
  FigureSeries fitted{"C* (Eq. 9 fit)", false, {}, {}, {}};
  FigureSeries estimated{"Rumpf mu_d Z phi / pi (Eq. 10)", true, {}, {}, {}};
  for (const CohesionRow& row : cohesion) {
    const std::string liquid = liquid_content_label(row.liquid_content);
    FigureSeries points{"simulation " + liquid, false, {}, {}, {}};
    double max_inverse = 0;
    for (const auto& q : row.quasistatic) {
      add_point(points, 1.0 / q.reduced_pressure, q.mu_eff, q.mu_eff_err.value_or(0));
      max_inverse = std::max(max_inverse, 1.0 / q.reduced_pressure);
    }
    add_if_any(mohr, points);
    if (row.fit.fit) {
      mohr.series.push_back(
          twin::mohr_coulomb_line("Eq. 9 fit, " + liquid, *row.fit.fit, max_inverse, line_points));
      add_point(fitted, row.liquid_content, row.fit.fit->cohesion.value,
                row.fit.fit->cohesion.standard_error);
    }
    if (row.rumpf_cohesion) {
      add_point(estimated, row.liquid_content, row.rumpf_cohesion->value, 0);
    }
  }
  for (auto& series : quasistatic_experiments(cells, experiments)) add_if_any(mohr, series);
  add_if_any(rumpf, fitted);
  add_if_any(rumpf, estimated);
  figures.push_back(std::move(mohr));
  figures.push_back(std::move(rumpf));
}

}  // namespace

ExperimentMatches matching_experiments(const ReportCells& cells,
                                       std::span<const v1::SteadyStateRecord> experiments,
                                       const twin::MatchTolerances& tolerances) {
  ExperimentMatches matches(cells.series.size());
  for (std::size_t s = 0; s < cells.series.size(); ++s)
    for (const auto& e : experiments)
      if (describes(cells.series[s], e, tolerances)) matches[s].push_back(&e);
  return matches;
}

std::vector<FigureData> campaign_figures(const ReportCells& cells,
                                         std::span<const CohesionRow> cohesion,
                                         const ExperimentMatches& experiments, int line_points) {
  std::vector<FigureData> figures;
  add_rheology_figures(cells, experiments, figures);
  add_cohesion_figures(cells, cohesion, experiments, line_points, figures);
  return figures;
}

}  // namespace meniscus::campaign
