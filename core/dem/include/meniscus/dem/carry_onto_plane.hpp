#pragma once
// Rotates a stored tangential vector onto the plane normal to n, keeping its magnitude (the
// Mindlin spring).
// The rescale is 1/sqrt(1 - x), x = (n.t)^2 / |t|^2 the fraction of |t|^2 that the projection
// removes. A contact turns by a tiny angle per step (x ~ 1e-10), where the series
// 1 + x/2 + 3x^2/8 is exact to below rounding (next term 5x^3/16 < 4e-19 for x < 1e-6).
// Written on components with its three cases (no vector, small turn, large turn) as selects, so
// that the batch loops vectorise it; the one-pair evaluator calls the same code (the same bits).
#include <cmath>

#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

[[gnu::always_inline]] inline void carry_onto_plane(double& t_x, double& t_y, double& t_z,
                                                    double n_x, double n_y, double n_z) {
  const double before2 = t_x * t_x + t_y * t_y + t_z * t_z;
  const double along = n_x * t_x + n_y * t_y + n_z * t_z;
  t_x -= n_x * along;
  t_y -= n_y * along;
  t_z -= n_z * along;
  const double removed2 = along * along;
  const double x = removed2 / before2;
  const double after2 = t_x * t_x + t_y * t_y + t_z * t_z;
  const double series = 1.0 + x * (0.5 + 0.375 * x);
  const double exact = after2 > 0 ? std::sqrt(before2 / after2) : 1.0;
  const double carry = before2 == 0 ? 1.0 : (removed2 < 1e-6 * before2 ? series : exact);
  t_x *= carry;
  t_y *= carry;
  t_z *= carry;
}

inline void carry_onto_plane(Vec3& t, const Vec3& n) {
  carry_onto_plane(t.x(), t.y(), t.z(), n.x(), n.y(), n.z());
}

}  // namespace meniscus::dem
