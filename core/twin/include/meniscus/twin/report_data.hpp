#pragma once
// The numbers behind the report's figures (physics.md section 7), computed from steady
// states and comparisons alone so that they can be tested without files or a plotter:
//   mu_eff_vs_inertial_number, solid_fraction_vs_inertial_number: per P*, experiment points with
//     error bars, simulation lines (fitted laws, or the simulations joined in I);
//   quasistatic_friction_vs_inverse_reduced_pressure: mu_0 per (liquid content, P*) with the
//     Mohr-Coulomb line (Eq. 9) fitted over P* >= 2;
//   cohesion_vs_liquid_content: C* of those fits with Rumpf's estimate (Eq. 10);
//   predicted_vs_measured_friction: Eq. 11 (with a dry mu_d(I)) and the DEM comparisons against
//     the measured mu_eff, with the identity line.
#include <span>
#include <string>
#include <vector>

#include "meniscus/twin/comparator.hpp"
#include "meniscus/twin/steady_point.hpp"

namespace meniscus::twin {

struct FigureSeries {
  std::string label;
  bool line = false;  // drawn as a line; otherwise points with error bars
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> y_err;  // same length as y (0 for lines)
};

struct FigureData {
  std::string name;  // file stem
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  std::vector<FigureSeries> series;
  bool empty() const;
};

struct ReportOptions {
  double quasistatic_max_inertial_number = 2e-3;  // "I ~ 1e-3": the quasistatic runs
  double mohr_coulomb_min_reduced_pressure = 2;   // where the paper finds Eq. 9 holds
  double coordination = rheology::kPaperCoordination;
  double reduced_pressure_rel = 0.10;  // P* values this close form one group
  double liquid_content_rel = 0.10;
  int line_points = 40;
  // The simulations' own points (with error bars) beside their line, as "simulation <group>
  // points" (the dashboard shows both; the report the line alone).
  bool simulation_points = false;
};

// Inverse-variance weighted mean of one quantity's values (mu_0 or phi_0 of a group); the plain
// mean with its standard error when a value has no error.
Estimate mean_estimate(std::span<const Estimate> values);

// The Eq. 9 line mu_MC + C* u of a fit, u = 1/P* from 0 to 1.1 times the largest 1/P* of its
// points, in `line_points` steps.
FigureSeries mohr_coulomb_line(std::string label, const rheology::MohrCoulombFit& fit,
                               double max_inverse_reduced_pressure, int line_points);

std::vector<FigureData> report_figures(std::span<const SteadyPoint> experiments,
                                       std::span<const SteadyPoint> simulations,
                                       std::span<const Comparison> comparisons,
                                       const ReportOptions& options = {});

}  // namespace meniscus::twin
