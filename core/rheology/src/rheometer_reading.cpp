#include "meniscus/rheology/rheometer_reading.hpp"

#include "meniscus/rheology/control_numbers.hpp"

namespace meniscus::rheology {

DerivedReading derive_reading(const AnnularCell& cell, const GranularSample& sample,
                              const RheometerReading& reading, double gravity_m_s2) {
  DerivedReading derived;
  derived.shear_stress_pa = shear_stress_from_torque(cell, reading.torque_nm);
  derived.normal_stress_pa =
      normal_stress(cell, reading.normal_force_n, sample.grain_mass_kg, gravity_m_s2);
  derived.shear_rate_per_s = mean_shear_rate(cell, reading.angular_velocity_rad_s, reading.gap_m);
  derived.shear_strain = shear_strain(cell, reading.angle_rad, reading.gap_m);
  derived.solid_fraction =
      solid_fraction(cell, sample.grain_mass_kg, sample.grain_density_kg_m3, reading.gap_m);
  derived.mu_eff = derived.shear_stress_pa / derived.normal_stress_pa;
  derived.inertial_number = inertial_number(derived.shear_rate_per_s, sample.grain_diameter_m,
                                            derived.normal_stress_pa, sample.grain_density_kg_m3);
  if (sample.surface_tension_n_m > 0.0) {
    const double f0_n = capillary_force_max(sample.grain_diameter_m, sample.surface_tension_n_m,
                                            sample.contact_angle_rad);
    derived.reduced_pressure =
        reduced_pressure(derived.normal_stress_pa, sample.grain_diameter_m, f0_n);
  }
  return derived;
}

}  // namespace meniscus::rheology
