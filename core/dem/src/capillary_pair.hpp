#pragma once
// The capillary (and viscous) bridge between two bonded grains that are apart (0 < h).
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/dem/capillary.hpp"
#include "meniscus/dem/effect_set.hpp"
#include "meniscus/dem/viscous_bridge.hpp"

namespace meniscus::dem {

struct CapillaryPairForce {
  bool intact = false;
  double normal = 0;               // along n (from j to i); negative = attraction
  double viscous_coefficient = 0;  // c in F_v = -c v_n
};

// The viscous force is applied with the coefficient an implicit update of the pair would see,
// c / (1 + c dt / m*): identical to c while c dt << m*, and never able to reverse the relative
// normal velocity within one step, which an explicit c could near h_min (c dt / m* ~ 20 there
// at the lab's viscosity), making the integration unstable.
template <EffectSet E, typename Constants>
inline CapillaryPairForce capillary_pair_force(const Constants& k, double r_star, double m_star,
                                               double gap, double v_n) {
  CapillaryPairForce f;
  if (gap > k.rupture_distance) return f;
  f.intact = true;
  const double f0 = formulas::pair_capillary_force_max(k.surface_tension_cos, r_star);
  f.normal = -capillary::bridge_force(k.law, f0, r_star, k.bridge_volume, gap);
  if constexpr (E.viscous_bridge) {
    const double c =
        viscous_bridge::coefficient(k.viscosity, r_star, k.bridge_volume, gap, k.min_gap);
    f.viscous_coefficient = c / (1.0 + c * k.dt / m_star);
    f.normal -= f.viscous_coefficient * v_n;
  }
  return f;
}

}  // namespace meniscus::dem
