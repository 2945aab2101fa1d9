#pragma once
// Restitution <-> damping ratio for a Hertz contact with damping F_D = -2 zeta sqrt(m* k_n) v_n.
// With k_n ~ delta^(1/2) the restitution does not depend on the impact velocity, but the map
// zeta -> e differs from the linear-spring one; we integrate the dimensionless collision instead
// of using a fitted polynomial, so the engine reproduces the requested e to the integrator's error.

namespace meniscus::dem {

// Restitution of a head-on Hertz collision with damping ratio zeta (0 <= zeta).
double hertz_restitution(double damping_ratio);

// The damping ratio that gives restitution e (0 < e <= 1); e = 1 gives 0.
double hertz_damping_ratio(double restitution);

}  // namespace meniscus::dem
