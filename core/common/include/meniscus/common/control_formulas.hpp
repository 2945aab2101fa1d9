#pragma once
// The formulas of the control numbers and of the pendular bridge's size and strength (physics.md
// sections 1 and 3), each written once and without argument checks.
//
// They live here, not in core/rheology, because core/dem may depend on nothing but core/common
// and needs F0 for every bonded pair. Everything outside core/dem calls core/rheology's
// control_numbers.hpp, which checks the arguments and then evaluates these. The order of the
// operations is part of each formula: the engine's timeseries are reproduced bit for bit, and a
// reordered product changes their last bits.
#include <cmath>

#include "meniscus/common/constants.hpp"

namespace meniscus::formulas {

// I = gamma_dot d / sqrt(sigma_n / rho).
inline double inertial_number(double shear_rate_per_s, double grain_diameter_m,
                              double normal_stress_pa, double grain_density_kg_m3) {
  return shear_rate_per_s * grain_diameter_m / std::sqrt(normal_stress_pa / grain_density_kg_m3);
}

// gamma_dot = I sqrt(sigma_n / rho) / d.
inline double shear_rate_from_inertial_number(double inertial_number, double grain_diameter_m,
                                              double normal_stress_pa, double grain_density_kg_m3) {
  return inertial_number * std::sqrt(normal_stress_pa / grain_density_kg_m3) / grain_diameter_m;
}

// F0 = 2 pi R Gamma cos(theta), R = 2 R*: the largest force of one bridge, reached at contact.
// For equal grains of diameter d (R* = d / 4) it is pi d Gamma cos(theta).
inline double capillary_force_max(double grain_diameter_m, double surface_tension_n_m,
                                  double contact_angle_rad) {
  return kPi * grain_diameter_m * surface_tension_n_m * std::cos(contact_angle_rad);
}

// The same F0 for one pair of effective radius R*, from the run's Gamma cos(theta): the engine
// evaluates it for every bonded pair, so the cosine is taken once per run, not per pair.
inline double pair_capillary_force_max(double surface_tension_cos, double effective_radius_m) {
  return surface_tension_cos * 4.0 * kPi * effective_radius_m;
}

// P* = sigma_n d^2 / F0.
inline double reduced_pressure(double normal_stress_pa, double grain_diameter_m,
                               double capillary_force_max_n) {
  return normal_stress_pa * grain_diameter_m * grain_diameter_m / capillary_force_max_n;
}

// sigma_n = P* F0 / d^2.
inline double normal_stress_from_reduced_pressure(double reduced_pressure, double grain_diameter_m,
                                                  double capillary_force_max_n) {
  return reduced_pressure * capillary_force_max_n / (grain_diameter_m * grain_diameter_m);
}

// kappa = (E / ((1 - nu^2) sigma_n))^(2/3).
inline double stiffness_level(double young_modulus_pa, double poisson_ratio,
                              double normal_stress_pa) {
  const double reduced_modulus_pa = young_modulus_pa / (1.0 - poisson_ratio * poisson_ratio);
  return std::pow(reduced_modulus_pa / normal_stress_pa, 2.0 / 3.0);
}

// E = sigma_n kappa^(3/2) (1 - nu^2), the inverse of stiffness_level.
inline double young_modulus_from_stiffness_level(double stiffness_level, double poisson_ratio,
                                                 double normal_stress_pa) {
  const double reduced_modulus_pa = normal_stress_pa * std::pow(stiffness_level, 1.5);
  return reduced_modulus_pa * (1.0 - poisson_ratio * poisson_ratio);
}

// V = 2 epsilon (pi d^3 / 6) / z: the liquid of a grain, a fraction epsilon of its volume, shared
// by its z bridges, each of which it shares with one neighbour.
inline double bridge_volume(double liquid_content, double grain_diameter_m,
                            double bridges_per_grain) {
  const double d = grain_diameter_m;
  return 2.0 * liquid_content * (kPi * d * d * d / 6.0) / bridges_per_grain;
}

}  // namespace meniscus::formulas
