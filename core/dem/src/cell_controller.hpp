#pragma once
// How the cell follows the stress (physics.md section 5: "L_y is a degree of freedom").
// Pressure mode, shear phase: L_y moves like a wall of mass M_c = the grains' total mass,
// pushed by the stress error and damped:
//   M_c d2L_y/dt2 = (sigma_yy - sigma_n) L_x L_z - C dL_y/dt,
// written for the strain rate s = (dL_y/dt)/L_y (the s^2 term is negligible at these rates):
//   ds/dt = (sigma_yy - sigma_n) / (rho phi L_y^2) - gamma_c s.
// Because <ds/dt> = 0 and <s> = 0 in a steady state, the mean sigma_yy equals sigma_n without
// bias (a first-order law weighted by a fluctuating gain, tried first, was 15 % off in a dense
// flow). The wall oscillates on the packing at about c / L_y, the time a stress wave needs to
// cross the cell: fast against the shear (1 / gamma_dot = t_i / I, t_i = d sqrt(rho / sigma_n)),
// slow against a contact. The packing's own dissipation damps it; gamma_c = 2 sqrt(sigma_n /
// (rho phi)) / L_y only adds the damping a loose packing (modulus ~ sigma_n) would need, so the
// cell is not over-damped when the packing is stiff (an affine-stiffness estimate of the modulus,
// tried too, over-damped it and slowed the approach to the target by an order of magnitude).
// |s| is capped at r_max = 0.05 / t_i.
// Preparation: an approach at s = -r_max (1 - p / sigma_n) on all three lengths until the mean
// stress p first reaches sigma_n (a loose gas has no modulus), then the same law on p, isotropic,
// with L = V^(1/3). Volume mode: the preparation compresses at r_max to
// the target solid fraction; the shear phase runs at constant volume.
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

  // `current` is the cell's strain rate now; returns the rate for the next step.
  Vec3 rates(Phase phase, const Vec3& current, const Tensor3& stress, double solid_fraction,
             const Vec3& length, double dt) {
    if (mode == CellMode::kVolume) {
      if (phase == Phase::kShear || solid_fraction >= target_solid_fraction) return Vec3::Zero();
      // Volume shrinks by (1 + r dt)^3: land on the target instead of overshooting it.
      const double needed = (std::cbrt(solid_fraction / target_solid_fraction) - 1.0) / dt;
      const double r = std::max(-max_rate, needed);
      return Vec3(r, r, r);
    }
    if (phase == Phase::kShear) {
      const double s = wall(current.y(), stress(1, 1), solid_fraction, length.y(), dt);
      return Vec3(0, s, 0);
    }
    const double pressure = (stress(0, 0) + stress(1, 1) + stress(2, 2)) / 3.0;
    if (pressure >= target_stress_pa) approach_done = true;
    if (!approach_done) {
      const double r = -max_rate * (1.0 - pressure / target_stress_pa);
      return Vec3(r, r, r);
    }
    const double side = std::cbrt(length.x() * length.y() * length.z());
    const double s = wall(current.x(), pressure, solid_fraction, side, dt);
    return Vec3(s, s, s);
  }

 private:
  double wall(double rate, double measured, double solid_fraction, double length,
              double dt) const {
    const double bulk_density = solid_fraction * density_kg_m3;
    const double damping = 2.0 * std::sqrt(target_stress_pa / bulk_density) / length;
    const double accel = (measured - target_stress_pa) / (bulk_density * length * length);
    // Semi-implicit in the damping: stable for any damping * dt.
    const double next = (rate + dt * accel) / (1.0 + dt * damping);
    return std::clamp(next, -max_rate, max_rate);
  }
};

}  // namespace meniscus::dem
