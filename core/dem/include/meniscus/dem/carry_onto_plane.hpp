#pragma once
// Rotates a stored tangential vector onto the plane normal to n, keeping its magnitude (the
// Mindlin spring, the rolling spring).
// The rescale is 1/sqrt(1 - x), x = (n.t)^2 / |t|^2 the fraction of |t|^2 that the projection
// removes. A contact turns by a tiny angle per step (x ~ 1e-10), where the series
// 1 + x/2 + 3x^2/8 is exact to below rounding (next term 5x^3/16 < 4e-19 for x < 1e-6) and saves
// a square root and a division per contact on the pair loop's longest chain.
#include <cmath>

#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

inline void carry_onto_plane(Vec3& t, const Vec3& n) {
  const double before2 = t.squaredNorm();
  if (before2 == 0) return;
  const double along = n.dot(t);
  t -= n * along;
  const double removed2 = along * along;
  if (removed2 < 1e-6 * before2) {
    const double x = removed2 / before2;
    t *= 1.0 + x * (0.5 + 0.375 * x);
    return;
  }
  const double after2 = t.squaredNorm();
  if (after2 > 0) t *= std::sqrt(before2 / after2);
}

}  // namespace meniscus::dem
