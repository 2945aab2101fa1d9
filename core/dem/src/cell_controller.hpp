#pragma once
// How the cell follows the stress (physics.md section 5: "L_y is a degree of freedom").
// Pressure mode, shear phase: L_y moves like a wall of mass M_c = 0.1 x the grains' mass, pushed
// by the stress error and damped:
//   M_c d2L_y/dt2 = (sigma_yy - sigma_n) L_x L_z - C dL_y/dt,
// written for the strain rate s = (dL_y/dt)/L_y (the s^2 term is negligible at these rates):
//   ds/dt = (sigma_yy - sigma_n) / (0.1 rho phi L_y^2) - gamma_c s.
// Because <ds/dt> = 0 and <s> = 0 in a steady state, the mean sigma_yy equals sigma_n without
// bias (a first-order law weighted by a fluctuating gain, tried first, was 15 % off in a dense
// flow). On a dense packing the wall oscillates at about c / L_y / sqrt(0.1), c the sound speed:
// fast against the shear (1 / gamma_dot = t_i / I, t_i = d sqrt(rho / sigma_n)), slow against a
// contact (omega dt < 0.01 even at kappa = 1e5), and the packing's own dissipation damps it.
// gamma_c = 2 x 2 omega_g, with omega_g = sqrt(sigma_n / (0.1 rho phi)) / L_y the frequency the
// wall would have on a packing as soft as sigma_n: over-damped on a loose or collisional packing,
// where the stress answers a compression only after the grains have collided (~1 / gamma_dot),
// lightly damped on a stiff one. Measured on 250-500 grains: with the grains' full mass and
// critical damping the cell drifted for a strain of 2 at I = 0.5 (mean sigma_yy 30 % low); with
// the values here the mean is within 0.3 % at I = 0.05 and 0.5.
// |s| is capped at 0.5 / t_i (a guard only: a collisional flow at I = 0.5 dilates at ~ gamma_dot).
// Preparation: an approach at s = -r_a (1 - p / sigma_n), r_a = 0.05 / t_i, on all three lengths
// until the mean stress p first reaches sigma_n (a loose gas has no modulus), then the same law on
// p, isotropic, with L = V^(1/3). Volume mode: the preparation compresses at r_max to the target
// solid fraction at r_a; the shear phase runs at constant volume.
#include <algorithm>
#include <cmath>

#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/params.hpp"

namespace meniscus::dem {

inline constexpr double kWallMassFraction = 0.1;
inline constexpr double kWallDampingFactor = 2.0;

struct CellController {
  CellMode mode = CellMode::kPressure;
  double target_stress_pa = 0;
  double target_solid_fraction = 0;
  double inertial_time_s = 0;  // t_i
  double density_kg_m3 = 0;
  double approach_rate = 0;    // r_a [1/s]
  double max_rate = 0;         // guard on |s| [1/s]
  bool approach_done = false;  // the preparation's mean stress has reached the target once

  // `current` is the cell's strain rate now; returns the rate for the next step.
  Vec3 rates(Phase phase, const Vec3& current, const Tensor3& stress, double solid_fraction,
             const Vec3& length, double dt) {
    if (mode == CellMode::kVolume) {
      if (phase == Phase::kShear || solid_fraction >= target_solid_fraction) return Vec3::Zero();
      // Volume shrinks by (1 + r dt)^3: land on the target instead of overshooting it.
      const double needed = (std::cbrt(solid_fraction / target_solid_fraction) - 1.0) / dt;
      const double r = std::max(-approach_rate, needed);
      return Vec3(r, r, r);
    }
    if (phase == Phase::kShear) {
      const double s = wall(current.y(), stress(1, 1), solid_fraction, length.y(), dt);
      return Vec3(0, s, 0);
    }
    const double pressure = (stress(0, 0) + stress(1, 1) + stress(2, 2)) / 3.0;
    if (pressure >= target_stress_pa) approach_done = true;
    if (!approach_done) {
      const double r = -approach_rate * (1.0 - pressure / target_stress_pa);
      return Vec3(r, r, r);
    }
    const double side = std::cbrt(length.x() * length.y() * length.z());
    const double s = wall(current.x(), pressure, solid_fraction, side, dt);
    return Vec3(s, s, s);
  }

 private:
  double wall(double rate, double measured, double solid_fraction, double length, double dt) const {
    const double bulk_density = solid_fraction * density_kg_m3 * kWallMassFraction;
    const double damping =
        kWallDampingFactor * 2.0 * std::sqrt(target_stress_pa / bulk_density) / length;
    const double accel = (measured - target_stress_pa) / (bulk_density * length * length);
    // Semi-implicit in the damping: stable for any damping * dt.
    const double next = (rate + dt * accel) / (1.0 + dt * damping);
    return std::clamp(next, -max_rate, max_rate);
  }
};

}  // namespace meniscus::dem
