#include "meniscus/rheology/annular_cell.hpp"

#include "argument_checks.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::rheology {

using detail::require_finite;
using detail::require_non_negative;
using detail::require_positive;

void validate(const AnnularCell& cell) {
  require_positive("inner_radius_m", cell.inner_radius_m);
  require_positive("outer_radius_m", cell.outer_radius_m);
  if (cell.inner_radius_m >= cell.outer_radius_m)
    throw InputError("outer_radius_m", "must be larger than inner_radius_m");
}

double annulus_area_m2(const AnnularCell& cell) {
  validate(cell);
  const double ri = cell.inner_radius_m;
  const double ro = cell.outer_radius_m;
  return kPi * (ro * ro - ri * ri);
}

double shear_stress_from_torque(const AnnularCell& cell, double torque_nm) {
  validate(cell);
  require_finite("torque_nm", torque_nm);
  const double ri = cell.inner_radius_m;
  const double ro = cell.outer_radius_m;
  return 3.0 * torque_nm / (2.0 * kPi * (ro * ro * ro - ri * ri * ri));
}

double normal_stress(const AnnularCell& cell, double normal_force_n, double grain_mass_kg,
                     double gravity_m_s2) {
  require_finite("normal_force_n", normal_force_n);
  require_non_negative("grain_mass_kg", grain_mass_kg);
  require_non_negative("gravity_m_s2", gravity_m_s2);
  return (normal_force_n + 0.5 * grain_mass_kg * gravity_m_s2) / annulus_area_m2(cell);
}

double mean_shear_rate(const AnnularCell& cell, double angular_velocity_rad_s, double gap_m) {
  validate(cell);
  require_finite("angular_velocity_rad_s", angular_velocity_rad_s);
  require_positive("gap_m", gap_m);
  return angular_velocity_rad_s * (cell.outer_radius_m + cell.inner_radius_m) / (2.0 * gap_m);
}

double shear_strain(const AnnularCell& cell, double angle_rad, double gap_m) {
  validate(cell);
  require_finite("angle_rad", angle_rad);
  require_positive("gap_m", gap_m);
  return angle_rad * (cell.outer_radius_m + cell.inner_radius_m) / (2.0 * gap_m);
}

double solid_fraction(const AnnularCell& cell, double grain_mass_kg, double grain_density_kg_m3,
                      double gap_m) {
  require_non_negative("grain_mass_kg", grain_mass_kg);
  require_positive("grain_density_kg_m3", grain_density_kg_m3);
  require_positive("gap_m", gap_m);
  return grain_mass_kg / (grain_density_kg_m3 * gap_m * annulus_area_m2(cell));
}

}  // namespace meniscus::rheology
