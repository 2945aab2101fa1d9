#pragma once
// Normal viscous force of a liquid bridge (Pitois, Moucheront & Chateau 2000), 0 < h <= D0:
//   F_v = -6 pi eta R^2 v_n / max(h, h_min) * (1 - 1 / sqrt(1 + 2 V / (pi R h^2)))^2,  R = 2 R*.
// v_n > 0 is separation; the force opposes it. h_min regularises the lubrication singularity.
#include <algorithm>
#include <cmath>

#include "meniscus/common/constants.hpp"

namespace meniscus::dem::viscous_bridge {

// Damping coefficient c such that F_v = -c v_n.
inline double coefficient(double viscosity, double r_star, double volume_m3, double gap_m,
                          double min_gap_m) {
  const double radius = 2.0 * r_star;
  // The 1/h divergence is regularised; the shape factor (-> 1 as h -> 0) is not.
  const double shape =
      1.0 - 1.0 / std::sqrt(1.0 + 2.0 * volume_m3 / (kPi * radius * gap_m * gap_m));
  return 6.0 * kPi * viscosity * radius * radius / std::max(gap_m, min_gap_m) * shape * shape;
}

}  // namespace meniscus::dem::viscous_bridge
