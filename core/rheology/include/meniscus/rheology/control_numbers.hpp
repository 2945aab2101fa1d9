#pragma once
// Dimensionless control numbers of a sheared wet granular material (physics.md section 1) and
// their inverses, so that a state given as (I, P*) can be turned into (gamma_dot, sigma_n) and
// back. Every argument is checked (positive where the physics needs it) with InputError, then
// the formula of meniscus/common/control_formulas.hpp is evaluated: the entry points for values
// nobody has validated yet (lab files, rheometer readings).

namespace meniscus::rheology {

// I = gamma_dot d / sqrt(sigma_n / rho) (the seed paper's definition; the variant
// gamma_dot sqrt(m / (d P)) is smaller by sqrt(pi / 6)).
double inertial_number(double shear_rate_per_s, double grain_diameter_m, double normal_stress_pa,
                       double grain_density_kg_m3);

// gamma_dot = I sqrt(sigma_n / rho) / d, the inverse of inertial_number.
double shear_rate_from_inertial_number(double inertial_number, double grain_diameter_m,
                                       double normal_stress_pa, double grain_density_kg_m3);

// F0 = pi d Gamma cos(theta): the largest force of one pendular bridge (reached at contact).
double capillary_force_max(double grain_diameter_m, double surface_tension_n_m,
                           double contact_angle_rad = 0.0);

// P* = sigma_n d^2 / F0: confinement over cohesion; infinity is dry.
double reduced_pressure(double normal_stress_pa, double grain_diameter_m,
                        double capillary_force_max_n);

// sigma_n = P* F0 / d^2, the inverse of reduced_pressure.
double normal_stress_from_reduced_pressure(double reduced_pressure, double grain_diameter_m,
                                           double capillary_force_max_n);

// kappa = (E / ((1 - nu^2) sigma_n))^(2/3); contact deflection / d ~ 1 / kappa.
double stiffness_level(double young_modulus_pa, double poisson_ratio, double normal_stress_pa);

}  // namespace meniscus::rheology
