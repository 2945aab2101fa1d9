#pragma once
// The capillary bridge (physics.md section 3), hysteretic: it forms when two grains touch, pulls
// with -F0 while they touch, with the Maugis/Rabinovich or Willett law once they are apart, and
// ruptures at D0 = (1 + theta/2) V^(1/3) (Lian et al. 1993). Formulas: meniscus/dem/capillary.hpp.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "meniscus/common/control_formulas.hpp"
#include "meniscus/dem/capillary.hpp"
#include "meniscus/dem/effect_list.hpp"

namespace meniscus::dem {

struct Capillary {
  static constexpr std::string_view kName = "capillary";
  using Requires = EffectList<>;
  static constexpr bool kAuditable = true;
  static constexpr double kCostFactor = 1.3;  // docs/benchmarks.md, effects rows

  struct Params {
    double surface_tension_n_m = 0;
    double contact_angle_rad = 0;
    double bridge_volume_m3 = 0;
    CapillaryLaw law = CapillaryLaw::kMaugis;
  };

  // A bonded pair stays listed up to the rupture distance.
  static double extra_range(const Params& p) {
    return capillary::rupture_distance(p.bridge_volume_m3, p.contact_angle_rad);
  }

  struct Constants {
    double surface_tension_cos = 0;  // Gamma cos(theta)
    double bridge_volume = 0;
    double rupture_distance = 0;  // D0
    CapillaryLaw law = CapillaryLaw::kMaugis;
  };
  static Constants constants(const Params& p) {
    Constants c;
    c.surface_tension_cos = p.surface_tension_n_m * std::cos(p.contact_angle_rad);
    c.bridge_volume = p.bridge_volume_m3;
    c.rupture_distance = capillary::rupture_distance(p.bridge_volume_m3, p.contact_angle_rad);
    c.law = p.law;
    return c;
  }

  struct History {
    // The pair has touched since its last rupture. A bool, not a char type: a store of a char
    // may alias anything, and the pair loop would reload its pointers after each.
    bool bonded = false;
    void flip() {}
  };

  // A bonded pair interacts while apart.
  [[gnu::always_inline]] static bool holds_apart(const History& h) { return h.bonded; }

  // The bridge of a bonded pair apart (gap > 0): gone beyond D0.
  template <class K>
  [[gnu::always_inline]] static void apart_force(const K& k, double r_star, double gap,
                                                 ApartForce& f) {
    const Constants& c = k.template of<Capillary>();
    f.intact = gap <= c.rupture_distance;
    const double f0 = formulas::pair_capillary_force_max(c.surface_tension_cos, r_star);
    f.normal = -capillary::bridge_force(c.law, f0, r_star, c.bridge_volume, gap);
  }

  // Contact forms (or keeps) the bridge; forming one releases its binding energy (the
  // hysteresis of the rheology), which the audit books as dissipated.
  template <bool kAudit, class K>
  [[gnu::always_inline]] static void touch(const K& k, double r_star, double gap, History& h,
                                           double& dissipated_j) {
    if constexpr (kAudit) {
      if (!h.bonded) {
        const Constants& c = k.template of<Capillary>();
        const double f0 = formulas::pair_capillary_force_max(c.surface_tension_cos, r_star);
        dissipated_j -=
            capillary::bridge_energy(c.law, f0, r_star, c.bridge_volume, 0.0, c.rupture_distance) +
            f0 * gap;
      }
    }
    h.bonded = true;
  }

  // In contact the bridge pulls with F0.
  template <class K>
  [[gnu::always_inline]] static void contact_normal(const K& k, double r_star, double& f_normal) {
    f_normal -=
        formulas::pair_capillary_force_max(k.template of<Capillary>().surface_tension_cos, r_star);
  }

  // The energy of a bonded bridge, zero at rupture (the report's capillary_j).
  template <class K, class Report>
  static void add_stored_energy(const K& k, const History& h, double r_star, double gap,
                                Report& e) {
    const Constants& c = k.template of<Capillary>();
    if (h.bonded && gap <= c.rupture_distance) {
      const double f0 = formulas::pair_capillary_force_max(c.surface_tension_cos, r_star);
      e.capillary_j += capillary::bridge_energy(c.law, f0, r_star, c.bridge_volume,
                                                std::max(gap, 0.0), c.rupture_distance) +
                       (gap < 0 ? f0 * gap : 0.0);
    }
  }
};

using CapillaryParams = Capillary::Params;

}  // namespace meniscus::dem
