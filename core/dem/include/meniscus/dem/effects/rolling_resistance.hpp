#pragma once
// Rolling resistance (physics.md section 4): an elastic-plastic rolling spring carried with the
// contact (Ai et al. 2011, type C), stiffness k_r = k_t R*^2, capped at |M_r| <= mu_r R* F_H.
// The couple acts on the row grain, minus it on the second.
#include <cmath>
#include <string_view>

#include "meniscus/dem/carry_onto_plane.hpp"
#include "meniscus/dem/effect_list.hpp"
#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

struct RollingResistance {
  static constexpr std::string_view kName = "rolling_resistance";
  using Requires = EffectList<>;
  static constexpr bool kAuditable = false;   // its spring's losses are not booked
  static constexpr double kCostFactor = 1.5;  // docs/benchmarks.md, effects rows

  struct Params {
    double coefficient = 0;  // mu_r
  };

  static double extra_range(const Params&) { return 0.0; }

  struct Constants {
    double coefficient = 0;  // mu_r
  };
  static Constants constants(const Params& p) { return {p.coefficient}; }

  struct History {
    Vec3 rolling_torque{0, 0, 0};  // the spring's couple on the row grain [N m]
    void flip() { rolling_torque = -rolling_torque; }
  };
  struct Output {
    Vec3 rolling_torque{0, 0, 0};
    const Vec3& couple() const { return rolling_torque; }
  };

  // A bonded pair apart (capillary) has no rolling contact.
  [[gnu::always_inline]] static void lose_contact(History& h) { h.rolling_torque.setZero(); }

  // w_i, w_j the angular velocities, n from j to i, k_t the contact's tangential stiffness.
  template <class K>
  [[gnu::always_inline]] static void contact_couple(const K& k, const Vec3& n, const Vec3& w_i,
                                                    const Vec3& w_j, double k_t, double r_star,
                                                    double f_hertz, History& h, Output& out) {
    Vec3& m_r = h.rolling_torque;
    carry_onto_plane(m_r, n);
    const Vec3 w_rel = w_i - w_j;
    const Vec3 w_roll = w_rel - n * w_rel.dot(n);
    m_r -= (k_t * r_star * r_star * k.dt) * w_roll;
    const double m_cap = k.template of<RollingResistance>().coefficient * r_star * f_hertz;
    const double m2 = m_r.squaredNorm();
    if (m2 > m_cap * m_cap) m_r *= m_cap / std::sqrt(m2);
    out.rolling_torque = m_r;
  }
};

using RollingParams = RollingResistance::Params;

}  // namespace meniscus::dem
