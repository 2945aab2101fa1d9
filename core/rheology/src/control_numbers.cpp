#include "meniscus/rheology/control_numbers.hpp"

#include <cmath>

#include "argument_checks.hpp"
#include "meniscus/common/constants.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::rheology {

using detail::require_finite;
using detail::require_non_negative;
using detail::require_positive;

double inertial_number(double shear_rate_per_s, double grain_diameter_m, double normal_stress_pa,
                       double grain_density_kg_m3) {
  require_finite("shear_rate_per_s", shear_rate_per_s);
  require_positive("grain_diameter_m", grain_diameter_m);
  require_positive("normal_stress_pa", normal_stress_pa);
  require_positive("grain_density_kg_m3", grain_density_kg_m3);
  return formulas::inertial_number(shear_rate_per_s, grain_diameter_m, normal_stress_pa,
                                   grain_density_kg_m3);
}

double shear_rate_from_inertial_number(double inertial_number, double grain_diameter_m,
                                       double normal_stress_pa, double grain_density_kg_m3) {
  require_finite("inertial_number", inertial_number);
  require_positive("grain_diameter_m", grain_diameter_m);
  require_positive("normal_stress_pa", normal_stress_pa);
  require_positive("grain_density_kg_m3", grain_density_kg_m3);
  return formulas::shear_rate_from_inertial_number(inertial_number, grain_diameter_m,
                                                   normal_stress_pa, grain_density_kg_m3);
}

double capillary_force_max(double grain_diameter_m, double surface_tension_n_m,
                           double contact_angle_rad) {
  require_positive("grain_diameter_m", grain_diameter_m);
  require_non_negative("surface_tension_n_m", surface_tension_n_m);
  require_finite("contact_angle_rad", contact_angle_rad);
  // A wetting liquid (theta < pi/2) is needed for an attractive bridge.
  if (contact_angle_rad < 0.0 || contact_angle_rad >= kPi / 2.0)
    throw InputError("contact_angle_rad", "must be in [0, pi/2) for an attractive bridge");
  return formulas::capillary_force_max(grain_diameter_m, surface_tension_n_m, contact_angle_rad);
}

double reduced_pressure(double normal_stress_pa, double grain_diameter_m,
                        double capillary_force_max_n) {
  require_positive("normal_stress_pa", normal_stress_pa);
  require_positive("grain_diameter_m", grain_diameter_m);
  require_positive("capillary_force_max_n", capillary_force_max_n);
  return formulas::reduced_pressure(normal_stress_pa, grain_diameter_m, capillary_force_max_n);
}

double normal_stress_from_reduced_pressure(double reduced_pressure, double grain_diameter_m,
                                           double capillary_force_max_n) {
  require_positive("reduced_pressure", reduced_pressure);
  require_positive("grain_diameter_m", grain_diameter_m);
  require_positive("capillary_force_max_n", capillary_force_max_n);
  return formulas::normal_stress_from_reduced_pressure(reduced_pressure, grain_diameter_m,
                                                       capillary_force_max_n);
}

double stiffness_level(double young_modulus_pa, double poisson_ratio, double normal_stress_pa) {
  require_positive("young_modulus_pa", young_modulus_pa);
  require_finite("poisson_ratio", poisson_ratio);
  if (poisson_ratio <= -1.0 || poisson_ratio > 0.5)
    throw InputError("poisson_ratio", "must be in (-1, 0.5]");
  require_positive("normal_stress_pa", normal_stress_pa);
  return formulas::stiffness_level(young_modulus_pa, poisson_ratio, normal_stress_pa);
}

}  // namespace meniscus::rheology
