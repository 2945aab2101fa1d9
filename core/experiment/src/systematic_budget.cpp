#include "meniscus/experiment/systematic_budget.hpp"

#include <cmath>

#include "meniscus/experiment/lab_files.hpp"

namespace meniscus::experiment {

CalibrationBudget calibration_budget(const v1::Cell& cell, const v1::Sample& sample) {
  CalibrationBudget b;
  if (cell.has_torque_calibration_rel()) b.torque_rel = cell.torque_calibration_rel();
  if (cell.has_normal_force_calibration_rel())
    b.normal_force_rel = cell.normal_force_calibration_rel();
  if (cell.has_gap_zero_uncertainty_m()) b.gap_zero_m = cell.gap_zero_uncertainty_m();
  if (cell.has_radius_uncertainty_m()) b.radius_m = cell.radius_uncertainty_m();
  if (sample.has_mass_uncertainty_rel()) b.mass_rel = sample.mass_uncertainty_rel();
  return b;
}

SystematicUncertainty propagate(const CalibrationBudget& budget, const rheology::AnnularCell& cell,
                                double grain_mass_kg, const v1::SteadyState& steady) {
  const double ri = cell.inner_radius_m;
  const double ro = cell.outer_radius_m;
  const double ring = ro * ro - ri * ri;            // Eq. 5 and 8's area over pi
  const double cube = ro * ro * ro - ri * ri * ri;  // Eq. 4's
  // sigma_n = (F_n + m g / 2) / A: the weight's share of the normal stress carries the mass
  // error, the rest the force calibration.
  const double sigma_n = steady.normal_stress_pa();
  const double weight_share =
      sigma_n > 0 ? (grain_mass_kg * rheology::kLabGravity_m_s2 / 2) / (sigma_n * kPi * ring) : 0;
  const double force_share = 1 - weight_share;

  // Relative sensitivities d ln(mu_eff) / d ln(x) and d ln(phi) / d ln(x), times the relative
  // error of x (radii: d ln / dR times the absolute error).
  const double mu_torque = budget.torque_rel;
  const double mu_force = force_share * budget.normal_force_rel;
  const double mu_mass = weight_share * budget.mass_rel;
  const double mu_outer = (-3 * ro * ro / cube + 2 * ro / ring) * budget.radius_m;
  const double mu_inner = (3 * ri * ri / cube - 2 * ri / ring) * budget.radius_m;
  const double mu_rel = std::sqrt(mu_torque * mu_torque + mu_force * mu_force + mu_mass * mu_mass +
                                  mu_outer * mu_outer + mu_inner * mu_inner);

  const double gap = steady.gap_m();
  const double phi_gap = gap > 0 ? budget.gap_zero_m / gap : 0;
  const double phi_outer = 2 * ro / ring * budget.radius_m;
  const double phi_inner = 2 * ri / ring * budget.radius_m;
  const double phi_rel = std::sqrt(budget.mass_rel * budget.mass_rel + phi_gap * phi_gap +
                                   phi_outer * phi_outer + phi_inner * phi_inner);
  return {std::abs(steady.mu_eff()) * mu_rel, std::abs(steady.solid_fraction()) * phi_rel};
}

void add_systematic_uncertainty(const v1::Cell& cell, const v1::Sample& sample,
                                v1::SteadyState& steady) {
  const auto systematic = propagate(calibration_budget(cell, sample), to_annular_cell(cell),
                                    sample.grain_mass_kg(), steady);
  steady.set_mu_eff_systematic(systematic.mu_eff);
  steady.set_solid_fraction_systematic(systematic.solid_fraction);
}

}  // namespace meniscus::experiment
