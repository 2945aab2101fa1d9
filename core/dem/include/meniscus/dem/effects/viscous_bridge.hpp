#pragma once
// The normal lubrication force of a liquid bridge (Pitois et al. 2000) between bonded grains that
// are apart; it needs the capillary bridge. Formula: meniscus/dem/viscous_bridge.hpp.
#include <string_view>

#include "meniscus/dem/effect_list.hpp"
#include "meniscus/dem/effects/capillary.hpp"
#include "meniscus/dem/viscous_bridge.hpp"

namespace meniscus::dem {

struct ViscousBridge {
  static constexpr std::string_view kName = "viscous_bridge";
  using Requires = EffectList<Capillary>;
  static constexpr bool kAuditable = true;
  static constexpr double kCostFactor = 1.04;  // x the capillary cost (docs/benchmarks.md)

  struct Params {
    double viscosity_pa_s = 0;
    double min_gap_m = 0;
  };

  static double extra_range(const Params&) { return 0.0; }

  struct Constants {
    double viscosity = 0;
    double min_gap = 0;
  };
  static Constants constants(const Params& p) { return {p.viscosity_pa_s, p.min_gap_m}; }

  // Added to an intact bridge's force. The force is applied with the coefficient an implicit
  // update of the pair would see, c / (1 + c dt / m*): identical to c while c dt << m*, and never
  // able to reverse the relative normal velocity within one step, which an explicit c could near
  // h_min (c dt / m* ~ 20 there at the lab's viscosity), making the integration unstable.
  template <class K>
  [[gnu::always_inline]] static void apart_force(const K& k, double r_star, double m_star,
                                                 double gap, double v_n, ApartForce& f) {
    const ViscousBridge::Constants& v = k.template of<ViscousBridge>();
    const double c = viscous_bridge::coefficient(
        v.viscosity, r_star, k.template of<Capillary>().bridge_volume, gap, v.min_gap);
    f.viscous_coefficient = c / (1.0 + c * k.dt / m_star);
    f.normal -= f.viscous_coefficient * v_n;
  }
};

using ViscousBridgeParams = ViscousBridge::Params;

}  // namespace meniscus::dem
