#include "meniscus/twin/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "meniscus/common/constants.hpp"

namespace meniscus::twin {
namespace {

FigureData figure_of(std::string name, std::string title, std::string x_label,
                     std::string y_label) {
  FigureData figure;
  figure.name = std::move(name);
  figure.title = std::move(title);
  figure.x_label = std::move(x_label);
  figure.y_label = std::move(y_label);
  return figure;
}

// The experiments' points, then the simulations'.
std::vector<SteadyPoint> joined(std::span<const SteadyPoint> experiments,
                                std::span<const SteadyPoint> simulations) {
  std::vector<SteadyPoint> all(experiments.begin(), experiments.end());
  all.insert(all.end(), simulations.begin(), simulations.end());
  return all;
}

constexpr double kDryKey = std::numeric_limits<double>::infinity();

double reduced_pressure_key(const SteadyPoint& p) {
  return p.reduced_pressure.value_or(kDryKey);
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Clusters of `points` whose key lies within a relative tolerance of the cluster's first key.
std::vector<std::vector<SteadyPoint>> group_by(std::vector<SteadyPoint> points,
                                               const std::function<double(const SteadyPoint&)>& key,
                                               double relative_tolerance) {
  std::sort(points.begin(), points.end(),
            [&](const SteadyPoint& a, const SteadyPoint& b) { return key(a) < key(b); });
  std::vector<std::vector<SteadyPoint>> groups;
  double first = 0;
  for (auto& p : points) {
    const double k = key(p);
    const bool joins =
        !groups.empty() &&
        (k == first || (std::isfinite(k) && std::isfinite(first) &&
                        std::abs(k - first) <= relative_tolerance * std::abs(first)));
    if (!joins) {
      groups.emplace_back();
      first = k;
    }
    groups.back().push_back(std::move(p));
  }
  return groups;
}

std::string group_label(const SteadyPoint& p) {
  if (!p.reduced_pressure) return "dry";
  return "P* = " + format_number(*p.reduced_pressure) +
         ", eps = " + format_number(p.material.liquid_content);
}

std::vector<double> log_grid(double low, double high, int count) {
  std::vector<double> grid;
  for (int k = 0; k < count; ++k)
    grid.push_back(low * std::pow(high / low, static_cast<double>(k) / (count - 1)));
  return grid;
}

FigureSeries points_series(const std::string& label, const std::vector<SteadyPoint>& points,
                           bool friction) {
  FigureSeries series{label, false, {}, {}, {}};
  for (const auto& p : points) {
    const Estimate& y = friction ? p.mu_eff : p.solid_fraction;
    series.x.push_back(p.inertial_number);
    series.y.push_back(y.value);
    series.y_err.push_back(y.standard_error);
  }
  return series;
}

// The fitted law through the simulations of one group, or the simulations joined in I.
FigureSeries simulation_line(const std::string& label, std::vector<SteadyPoint> sims, bool friction,
                             int line_points) {
  FigureSeries series{label, true, {}, {}, {}};
  std::sort(sims.begin(), sims.end(), [](const SteadyPoint& a, const SteadyPoint& b) {
    return a.inertial_number < b.inertial_number;
  });
  const double low = sims.front().inertial_number;
  const double high = sims.back().inertial_number;
  if (sims.size() >= 3 && high > low) {
    std::vector<rheology::DataPoint> data;
    for (const auto& s : sims) {
      const Estimate& y = friction ? s.mu_eff : s.solid_fraction;
      data.push_back({s.inertial_number, y.value, std::nullopt});
    }
    try {
      std::function<double(double)> law;
      if (friction)
        law = [fit = rheology::fit_jop_friction(data)](double i) { return fit(i); };
      else
        law = [fit = rheology::fit_solid_fraction(data)](double i) { return fit(i); };
      bool finite = true;
      for (double i : log_grid(low, high, line_points)) {
        series.x.push_back(i);
        series.y.push_back(law(i));
        series.y_err.push_back(0);
        finite = finite && std::isfinite(series.y.back());
      }
      if (finite) {
        series.label += " (fitted law)";
        return series;
      }
    } catch (const std::exception&) {
      // fall through to the joined simulations
    }
    series.x.clear();
    series.y.clear();
    series.y_err.clear();
  }
  for (const auto& s : sims) {
    series.x.push_back(s.inertial_number);
    series.y.push_back(friction ? s.mu_eff.value : s.solid_fraction.value);
    series.y_err.push_back(0);
  }
  return series;
}

// Groups by liquid content, then by P*; dry points form one group.
std::vector<std::vector<SteadyPoint>> state_groups(std::vector<SteadyPoint> points,
                                                   const ReportOptions& options) {
  std::vector<std::vector<SteadyPoint>> result;
  for (auto& by_liquid : group_by(
           std::move(points), [](const SteadyPoint& p) { return p.material.liquid_content; },
           options.liquid_content_rel)) {
    for (auto& group :
         group_by(std::move(by_liquid), reduced_pressure_key, options.reduced_pressure_rel))
      result.push_back(std::move(group));
  }
  return result;
}

void add_rheology_figures(std::span<const SteadyPoint> experiments,
                          std::span<const SteadyPoint> simulations, const ReportOptions& options,
                          std::vector<FigureData>& figures) {
  const std::vector<SteadyPoint> all = joined(experiments, simulations);
  for (const bool friction : {true, false}) {
    FigureData figure =
        friction ? figure_of("mu_eff_vs_inertial_number",
                             "Effective friction against inertial number, per P*", "I", "mu_eff")
                 : figure_of("solid_fraction_vs_inertial_number",
                             "Solid fraction against inertial number, per P*", "I", "phi");
    figure.log_x = true;
    for (const auto& group : state_groups(all, options)) {
      std::vector<SteadyPoint> exp, sim;
      for (const auto& p : group) (p.source == Source::kExperiment ? exp : sim).push_back(p);
      const std::string label = group_label(group.front());
      if (!exp.empty())
        figure.series.push_back(points_series("experiment " + label, exp, friction));
      if (!sim.empty() && options.simulation_points)
        figure.series.push_back(points_series("simulation " + label + " points", sim, friction));
      if (!sim.empty())
        figure.series.push_back(
            simulation_line("simulation " + label, sim, friction, options.line_points));
    }
    figures.push_back(std::move(figure));
  }
}

struct QuasistaticGroup {
  double liquid_content = 0;
  double reduced_pressure = 0;
  Estimate friction;
  Estimate solid_fraction;
};

// mu_0 and phi_0 per (liquid content, P*) from the points at I <= the quasistatic bound.
std::vector<QuasistaticGroup> quasistatic_groups(std::span<const SteadyPoint> points,
                                                 const ReportOptions& options) {
  std::vector<SteadyPoint> slow;
  for (const auto& p : points)
    if (p.reduced_pressure && p.inertial_number <= options.quasistatic_max_inertial_number)
      slow.push_back(p);
  std::vector<QuasistaticGroup> groups;
  for (const auto& group : state_groups(slow, options)) {
    std::vector<Estimate> mu, phi;
    double p_star = 0;
    for (const auto& p : group) {
      mu.push_back(p.mu_eff);
      phi.push_back(p.solid_fraction);
      p_star += *p.reduced_pressure / static_cast<double>(group.size());
    }
    groups.push_back(
        {group.front().material.liquid_content, p_star, mean_estimate(mu), mean_estimate(phi)});
  }
  return groups;
}

// The dry quasistatic friction, when dry points exist.
std::optional<Estimate> dry_quasistatic_friction(std::span<const SteadyPoint> points,
                                                 const ReportOptions& options) {
  std::vector<Estimate> mu;
  for (const auto& p : points)
    if (!p.reduced_pressure && p.inertial_number <= options.quasistatic_max_inertial_number)
      mu.push_back(p.mu_eff);
  if (mu.empty()) return std::nullopt;
  return mean_estimate(mu);
}

// mu_d(I) from the dry points: Jop's law with at least three, else the nearest in log I.
std::function<std::optional<double>(double)> dry_friction_law(std::span<const SteadyPoint> points) {
  std::vector<SteadyPoint> dry;
  for (const auto& p : points)
    if (!p.reduced_pressure && p.inertial_number > 0) dry.push_back(p);
  if (dry.size() >= 3) {
    std::vector<rheology::DataPoint> data;
    for (const auto& p : dry) data.push_back({p.inertial_number, p.mu_eff.value, std::nullopt});
    try {
      auto fit = rheology::fit_jop_friction(data);
      return [fit](double i) -> std::optional<double> { return fit(i); };
    } catch (const std::exception&) {
    }
  }
  return [dry](double i) -> std::optional<double> {
    const SteadyPoint* nearest = nullptr;
    for (const auto& p : dry)
      if (nearest == nullptr || std::abs(std::log(p.inertial_number / i)) <
                                    std::abs(std::log(nearest->inertial_number / i)))
        nearest = &p;
    if (nearest == nullptr || std::abs(std::log(nearest->inertial_number / i)) > std::log(3.0))
      return std::nullopt;
    return nearest->mu_eff.value;
  };
}

void add_cohesion_figures(std::span<const SteadyPoint> experiments,
                          std::span<const SteadyPoint> simulations, const ReportOptions& options,
                          std::vector<FigureData>& figures) {
  FigureData mohr =
      figure_of("quasistatic_friction_vs_inverse_reduced_pressure",
                "Quasistatic friction mu_0 against 1/P*, Mohr-Coulomb (Eq. 9)", "1/P*", "mu_0");
  FigureData cohesion = figure_of(
      "cohesion_vs_liquid_content",
      "Dimensionless cohesion C* against liquid content, Rumpf (Eq. 10)", "liquid content", "C*");
  FigureSeries fitted{"C* (Mohr-Coulomb fit)", false, {}, {}, {}};
  FigureSeries rumpf{"Rumpf mu_d Z phi / pi", true, {}, {}, {}};

  const std::vector<SteadyPoint> all = joined(experiments, simulations);
  const auto dry_mu = dry_quasistatic_friction(all, options);

  for (const bool experiment : {true, false}) {
    const auto groups = quasistatic_groups(experiment ? experiments : simulations, options);
    // One Mohr-Coulomb line per liquid content.
    std::vector<std::vector<QuasistaticGroup>> by_liquid;
    for (const auto& g : groups) {
      if (by_liquid.empty() ||
          std::abs(g.liquid_content - by_liquid.back().front().liquid_content) >
              options.liquid_content_rel * by_liquid.back().front().liquid_content)
        by_liquid.emplace_back();
      by_liquid.back().push_back(g);
    }
    const std::string who = experiment ? "experiment" : "simulation";
    for (const auto& liquid : by_liquid) {
      const std::string eps = format_number(liquid.front().liquid_content);
      FigureSeries points{who + " eps = " + eps, false, {}, {}, {}};
      std::vector<rheology::DataPoint> data;
      std::vector<Estimate> phi;
      double max_inverse = 0;
      for (const auto& g : liquid) {
        points.x.push_back(1.0 / g.reduced_pressure);
        points.y.push_back(g.friction.value);
        points.y_err.push_back(g.friction.standard_error);
        max_inverse = std::max(max_inverse, 1.0 / g.reduced_pressure);
        phi.push_back(g.solid_fraction);
        if (g.reduced_pressure >= options.mohr_coulomb_min_reduced_pressure)
          data.push_back({g.reduced_pressure, g.friction.value,
                          g.friction.standard_error > 0
                              ? std::optional<double>(g.friction.standard_error)
                              : std::nullopt});
      }
      mohr.series.push_back(points);
      const Estimate phi_0 = mean_estimate(phi);
      std::optional<Estimate> mu_d = dry_mu;
      if (data.size() >= 2) {
        bool all_errors = true;
        for (const auto& d : data) all_errors = all_errors && d.y_error.has_value();
        if (!all_errors)
          for (auto& d : data) d.y_error.reset();
        try {
          const auto fit = rheology::fit_mohr_coulomb(data);
          mohr.series.push_back(mohr_coulomb_line(who + " Mohr-Coulomb eps = " + eps, fit,
                                                  max_inverse, options.line_points));
          fitted.label = "C* (Mohr-Coulomb fit)";
          fitted.x.push_back(liquid.front().liquid_content);
          fitted.y.push_back(fit.cohesion.value);
          fitted.y_err.push_back(fit.cohesion.standard_error);
          if (!mu_d) mu_d = fit.mu_mc;
        } catch (const std::exception&) {
        }
      }
      if (mu_d) {
        const Estimate c =
            rheology::rumpf_cohesion(*mu_d, Estimate{options.coordination, 0}, phi_0);
        rumpf.x.push_back(liquid.front().liquid_content);
        rumpf.y.push_back(c.value);
        rumpf.y_err.push_back(0);
      }
    }
  }
  if (!fitted.x.empty()) cohesion.series.push_back(fitted);
  if (!rumpf.x.empty()) cohesion.series.push_back(rumpf);
  figures.push_back(std::move(mohr));
  figures.push_back(std::move(cohesion));
}

void add_prediction_figure(std::span<const SteadyPoint> experiments,
                           std::span<const SteadyPoint> simulations,
                           std::span<const Comparison> comparisons, const ReportOptions& options,
                           std::vector<FigureData>& figures) {
  FigureData figure =
      figure_of("predicted_vs_measured_friction", "Predicted against measured mu_eff",
                "measured mu_eff", "predicted mu_eff");
  const std::vector<SteadyPoint> all = joined(experiments, simulations);
  const auto mu_d = dry_friction_law(all);
  FigureSeries effective{"effective stress (Eq. 11)", false, {}, {}, {}};
  for (const auto& p : experiments) {
    if (!p.reduced_pressure) continue;
    const auto dry = mu_d(p.inertial_number);
    if (!dry) continue;
    const double predicted = rheology::wet_friction_prediction(
        *dry, options.coordination, p.solid_fraction.value, *p.reduced_pressure);
    effective.x.push_back(p.mu_eff.value);
    effective.y.push_back(predicted);
    effective.y_err.push_back(0);
  }
  FigureSeries dem{"DEM simulation (comparisons)", false, {}, {}, {}};
  for (const auto& c : comparisons) {
    dem.x.push_back(c.experiment.mu_eff.value);
    dem.y.push_back(c.simulation_mu_eff.value);
    dem.y_err.push_back(c.simulation_mu_eff.standard_error);
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto* s : {&effective, &dem}) {
    for (std::size_t k = 0; k < s->x.size(); ++k) {
      low = std::min({low, s->x[k], s->y[k]});
      high = std::max({high, s->x[k], s->y[k]});
    }
  }
  if (!effective.x.empty()) figure.series.push_back(effective);
  if (!dem.x.empty()) figure.series.push_back(dem);
  if (std::isfinite(low)) {
    const double margin = 0.05 * std::max(high - low, 0.01);
    figure.series.push_back(
        {"identity", true, {low - margin, high + margin}, {low - margin, high + margin}, {0, 0}});
  }
  figures.push_back(std::move(figure));
}

}  // namespace

bool FigureData::empty() const {
  for (const auto& s : series)
    if (!s.x.empty()) return false;
  return true;
}

Estimate mean_estimate(std::span<const Estimate> values) {
  bool weighted = !values.empty();
  for (const auto& v : values) weighted = weighted && v.standard_error > 0;
  double sum = 0, weights = 0;
  for (const auto& v : values) {
    const double w = weighted ? 1.0 / (v.standard_error * v.standard_error) : 1.0;
    sum += w * v.value;
    weights += w;
  }
  const double mean = sum / weights;
  if (weighted) return {mean, std::sqrt(1.0 / weights)};
  double scatter = 0;
  for (const auto& v : values) scatter += (v.value - mean) * (v.value - mean);
  const double n = static_cast<double>(values.size());
  return {mean, n > 1 ? std::sqrt(scatter / (n - 1) / n) : 0.0};
}

FigureSeries mohr_coulomb_line(std::string label, const rheology::MohrCoulombFit& fit,
                               double max_inverse_reduced_pressure, int line_points) {
  FigureSeries line{std::move(label), true, {}, {}, {}};
  for (int k = 0; k < line_points; ++k) {
    const double u = 1.1 * max_inverse_reduced_pressure * k / (line_points - 1);
    line.x.push_back(u);
    line.y.push_back(fit.mu_mc.value + fit.cohesion.value * u);
    line.y_err.push_back(0);
  }
  return line;
}

std::vector<FigureData> report_figures(std::span<const SteadyPoint> experiments,
                                       std::span<const SteadyPoint> simulations,
                                       std::span<const Comparison> comparisons,
                                       const ReportOptions& options) {
  std::vector<FigureData> figures;
  add_rheology_figures(experiments, simulations, options, figures);
  add_cohesion_figures(experiments, simulations, options, figures);
  add_prediction_figure(experiments, simulations, comparisons, options, figures);
  return figures;
}

}  // namespace meniscus::twin
