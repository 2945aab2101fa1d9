#pragma once
// Capillary bridge in the pendular regime (physics.md section 3).
// F0 = 2 pi R Gamma cos(theta) with R = 2 R* (formulas::pair_capillary_force_max, the one
// definition shared with core/rheology); rupture distance D0 = (1 + theta/2) V^(1/3) (Lian,
// Thornton & Adams 1993, theta in radians).
// Force-distance laws for a gap 0 < h <= D0, attractive, magnitude returned (>= 0):
//  Maugis / Rabinovich (constant volume): F0 (1 - 1 / sqrt(1 + 2 V / (pi R h^2)))
//  Willett et al. 2000 (approximate): F0 / (1 + 1.05 s + 2.5 s^2), s = h sqrt(R / V)
// Valid for small bridges (V^(1/3) << R) and small contact angles.
#include <cmath>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/control_formulas.hpp"
namespace meniscus::dem {

enum class CapillaryLaw { kMaugis, kWillett };

}  // namespace meniscus::dem

namespace meniscus::dem::capillary {

inline double rupture_distance(double volume_m3, double contact_angle_rad) {
  return (1.0 + 0.5 * contact_angle_rad) * std::cbrt(volume_m3);
}

inline double maugis_force(double f0, double r_star, double volume_m3, double gap_m) {
  const double radius = 2.0 * r_star;
  return f0 * (1.0 - 1.0 / std::sqrt(1.0 + 2.0 * volume_m3 / (kPi * radius * gap_m * gap_m)));
}

inline double willett_force(double f0, double r_star, double volume_m3, double gap_m) {
  const double s = gap_m * std::sqrt(2.0 * r_star / volume_m3);
  return f0 / (1.0 + 1.05 * s + 2.5 * s * s);
}

inline double bridge_force(CapillaryLaw law, double f0, double r_star, double volume_m3,
                           double gap_m) {
  return law == CapillaryLaw::kWillett ? willett_force(f0, r_star, volume_m3, gap_m)
                                       : maugis_force(f0, r_star, volume_m3, gap_m);
}

// Potential energy of a bonded bridge at gap h (0 <= h <= D0), zero at rupture: U(h) = -int_h^D0 F.
// Maugis: int (1 - h / sqrt(h^2 + a^2)) dh = h - sqrt(h^2 + a^2), a^2 = 2 V / (pi R).
// Willett: int ds / (1 + 1.05 s + 2.5 s^2) = (2 / q) atan((5 s + 1.05) / q), q = sqrt(10 - 1.05^2).
inline double bridge_energy(CapillaryLaw law, double f0, double r_star, double volume_m3,
                            double gap_m, double rupture_m) {
  const double radius = 2.0 * r_star;
  if (law == CapillaryLaw::kWillett) {
    const double scale = std::sqrt(volume_m3 / radius);  // h = s * scale
    const double q = std::sqrt(10.0 - 1.05 * 1.05);
    auto antiderivative = [&](double h) {
      return 2.0 / q * std::atan((5.0 * h / scale + 1.05) / q) * scale;
    };
    return -f0 * (antiderivative(rupture_m) - antiderivative(gap_m));
  }
  const double a2 = 2.0 * volume_m3 / (kPi * radius);
  auto antiderivative = [&](double h) { return h - std::sqrt(h * h + a2); };
  return -f0 * (antiderivative(rupture_m) - antiderivative(gap_m));
}

}  // namespace meniscus::dem::capillary
