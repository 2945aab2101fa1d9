#pragma once
// How the cell follows the stress. Pressure mode, shear phase: first-order feedback on L_y,
//   (dL_y/dt) / L_y = clamp((sigma_yy - sigma_n) / (M T), -r_max, r_max),
// so the mean sigma_yy equals sigma_n exactly in a steady state (L_y bounded). M estimates the
// packing's modulus d sigma_yy / d e_yy from the contacts' affine stiffness, (1/V) sum k_n
// r_y^4 / r^2 (an upper bound: non-affine relaxation only slows the loop), floored at sigma_n so
// that a loose gas compresses at r_max. With M exact the stress error relaxes with time constant
// T, taken as the larger of half an inertial time t_i = d sqrt(rho / sigma_n) and four times the
// time a stress wave needs to cross the cell, L_y sqrt(phi rho / M): slow against contacts and
// waves, fast against the shear (1 / gamma_dot = t_i / I). r_max = 0.05 / t_i.
// Preparation: first an approach at the rate -r_max (1 - p / sigma_n) on all three lengths until
// the mean stress p first reaches sigma_n (a loose gas has no modulus worth estimating), then the
// same feedback as above on p, isotropic, with M = (1/3V) sum k_n r^2. Volume mode: the preparation compresses at r_max to the target solid
// fraction; the shear phase runs at constant volume.
#include <algorithm>
#include <cmath>

#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/params.hpp"

namespace meniscus::dem {

struct CellController {
  CellMode mode = CellMode::kPressure;
  double target_stress_pa = 0;
  double target_solid_fraction = 0;
  double inertial_time_s = 0;  // t_i
  double density_kg_m3 = 0;
  double max_rate = 0;  // r_max [1/s]
  bool approach_done = false;  // the preparation's mean stress has reached the target once

  // stiffness_*: the pair loop's affine stiffness sums divided by the cell volume [Pa].
  Vec3 rates(Phase phase, const Tensor3& stress, double solid_fraction, double stiffness_iso,
             double stiffness_yy, double cell_height, double dt) {
    if (mode == CellMode::kVolume) {
      if (phase == Phase::kShear || solid_fraction >= target_solid_fraction) return Vec3::Zero();
      // Volume shrinks by (1 + r dt)^3: land on the target instead of overshooting it.
      const double needed = (std::cbrt(solid_fraction / target_solid_fraction) - 1.0) / dt;
      const double r = std::max(-max_rate, needed);
      return Vec3(r, r, r);
    }
    if (phase == Phase::kShear) {
      return Vec3(0, feedback(stress(1, 1), stiffness_yy, solid_fraction, cell_height), 0);
    }
    const double pressure = (stress(0, 0) + stress(1, 1) + stress(2, 2)) / 3.0;
    if (pressure >= target_stress_pa) approach_done = true;
    if (!approach_done) {
      const double r = -max_rate * (1.0 - pressure / target_stress_pa);
      return Vec3(r, r, r);
    }
    const double r = feedback(pressure, stiffness_iso / 3.0, solid_fraction, cell_height);
    return Vec3(r, r, r);
  }

 private:
  double feedback(double measured, double modulus_estimate, double solid_fraction,
                  double cell_height) const {
    const double modulus = std::max(modulus_estimate, target_stress_pa);
    const double crossing = cell_height * std::sqrt(solid_fraction * density_kg_m3 / modulus);
    const double relax_time = std::max(0.5 * inertial_time_s, 4.0 * crossing);
    const double r = (measured - target_stress_pa) / (modulus * relax_time);
    return std::clamp(r, -max_rate, max_rate);
  }
};

}  // namespace meniscus::dem
