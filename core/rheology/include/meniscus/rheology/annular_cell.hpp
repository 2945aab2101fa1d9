#pragma once
// Annular shear cell conversions (physics.md section 6, Eq. 4-8 of Badetti et al. 2018).
// The cell is a ring between two radii; the grains fill it to a height h (the "gap") under the
// upper plate, which rotates and carries the normal force. All quantities in SI units.
#include <cmath>

#include "meniscus/common/constants.hpp"

namespace meniscus::rheology {

// Gravity used by the lab's Eq. 5 (physics.md uses g = 9.81 m/s^2).
inline constexpr double kLabGravity_m_s2 = 9.81;

struct AnnularCell {
  double inner_radius_m = 0;
  double outer_radius_m = 0;
};

// Throws InputError unless 0 < inner_radius_m < outer_radius_m (both finite).
void validate(const AnnularCell& cell);

// pi (R_o^2 - R_i^2): the area of the ring the plate presses on.
double annulus_area_m2(const AnnularCell& cell);

// Eq. 4: tau = 3 T / (2 pi (R_o^3 - R_i^3)), the stress for a uniform shear stress on the plate.
double shear_stress_from_torque(const AnnularCell& cell, double torque_nm);

// Eq. 5: sigma_n = (F_n + m g / 2) / (pi (R_o^2 - R_i^2)); half the grains' weight acts at
// mid-height.
double normal_stress(const AnnularCell& cell, double normal_force_n, double grain_mass_kg,
                     double gravity_m_s2 = kLabGravity_m_s2);

// Eq. 6: gamma_dot = Omega (R_o + R_i) / (2 h), the shear rate at the mean radius.
double mean_shear_rate(const AnnularCell& cell, double angular_velocity_rad_s, double gap_m);

// Eq. 7: gamma = varphi (R_o + R_i) / (2 h), with varphi the plate's angular displacement.
double shear_strain(const AnnularCell& cell, double angle_rad, double gap_m);

// Eq. 8: phi = m / (pi rho h (R_o^2 - R_i^2)).
double solid_fraction(const AnnularCell& cell, double grain_mass_kg, double grain_density_kg_m3,
                      double gap_m);

// Rheometers log the rotation in revolutions per minute.
inline double rpm_to_rad_per_s(double rotation_rpm) {
  return rotation_rpm * 2.0 * kPi / 60.0;
}

}  // namespace meniscus::rheology
