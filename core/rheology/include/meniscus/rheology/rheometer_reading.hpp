#pragma once
// One rheometer sample turned into rheology: Eq. 4-8 (annular_cell.hpp) then the control
// numbers (control_numbers.hpp). This is the conversion the ingest applies to every logged sample.
#include <optional>

#include "meniscus/rheology/annular_cell.hpp"

namespace meniscus::rheology {

// What was poured into the cell (the "sample" file).
struct GranularSample {
  double grain_mass_kg = 0;
  double grain_density_kg_m3 = 0;
  double grain_diameter_m = 0;
  double surface_tension_n_m = 0;  // 0 = dry: no reduced pressure
  double contact_angle_rad = 0;
};

// What the rheometer logs at one instant.
struct RheometerReading {
  double torque_nm = 0;
  double normal_force_n = 0;
  double gap_m = 0;  // height of the granular layer
  double angular_velocity_rad_s = 0;
  double angle_rad = 0;  // plate displacement since the start of the run
};

struct DerivedReading {
  double shear_stress_pa = 0;
  double normal_stress_pa = 0;
  double shear_rate_per_s = 0;
  double shear_strain = 0;
  double solid_fraction = 0;
  double mu_eff = 0;  // tau / sigma_n
  double inertial_number = 0;
  std::optional<double> reduced_pressure;  // empty when dry
};

DerivedReading derive_reading(const AnnularCell& cell, const GranularSample& sample,
                              const RheometerReading& reading,
                              double gravity_m_s2 = kLabGravity_m_s2);

}  // namespace meniscus::rheology
