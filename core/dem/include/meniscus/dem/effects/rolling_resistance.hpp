#pragma once
// Rolling resistance (physics.md section 4): an elastic-plastic rolling spring carried with the
// contact (Ai et al. 2011, type C), stiffness k_r = k_t R*^2, capped at |M_r| <= mu_r R* F_H.
// The couple acts on the row grain, minus it on the second.
#include <cmath>
#include <string_view>

#include "meniscus/dem/effect_list.hpp"
#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

struct RollingResistance {
  static constexpr std::string_view kName = "rolling_resistance";
  using Requires = EffectList<>;
  static constexpr bool kAuditable = false;    // its spring's losses are not booked
  static constexpr double kCostFactor = 1.35;  // docs/benchmarks.md, effects rows

  struct Params {
    double coefficient = 0;  // mu_r
  };

  static double extra_range(const Params&) { return 0.0; }

  struct Constants {
    double coefficient = 0;  // mu_r
  };
  static Constants constants(const Params& p) { return {p.coefficient}; }

  // The spring's couple on the row grain [N m], as three doubles, not a Vec3: the batch loop
  // keeps it by lane, and an Eigen member there keeps the loop from being vectorised.
  struct History {
    double torque_x = 0, torque_y = 0, torque_z = 0;
    Vec3 rolling_torque() const { return {torque_x, torque_y, torque_z}; }
    void flip() {
      torque_x = -torque_x;
      torque_y = -torque_y;
      torque_z = -torque_z;
    }
  };
  struct Output {
    double torque_x = 0, torque_y = 0, torque_z = 0;
    Vec3 rolling_torque() const { return {torque_x, torque_y, torque_z}; }
    Vec3 couple() const { return rolling_torque(); }
  };

  // A bonded pair apart (capillary) has no rolling contact.
  [[gnu::always_inline]] static void lose_contact(History& h) { h = History{}; }

  // The spring loaded by the rolling part of w_i - w_j, carried onto the contact plane and capped,
  // in one rescale: M = M_stored - spring (w_i - w_j), projected onto the plane (which also drops
  // the twist, w along n), is scaled by sqrt(min(|M_loaded|^2, M_cap^2) / |M|^2), where
  // |M_loaded|^2 = |M|^2 + (n . M_stored)^2 is the magnitude the carry keeps. One division and
  // one root per lane (the batch loop computes every lane); carrying before the load, as the
  // Mindlin spring does, then capping costs two of each more. The two orders differ by the
  // normal's turn in one step times that step's load. Branch-free.
  template <class K>
  [[gnu::always_inline]] static void contact_couple(const K& k, const ContactCoupleInput& c,
                                                    History& h, Output& out) {
    const double spring = c.tangential_stiffness * c.r_star * c.r_star * k.dt;
    const double stored_n = c.n_x * h.torque_x + c.n_y * h.torque_y + c.n_z * h.torque_z;
    const double w_n = c.w_x * c.n_x + c.w_y * c.n_y + c.w_z * c.n_z;
    const double along = stored_n - spring * w_n;
    double m_x = h.torque_x - spring * c.w_x - c.n_x * along;
    double m_y = h.torque_y - spring * c.w_y - c.n_y * along;
    double m_z = h.torque_z - spring * c.w_z - c.n_z * along;
    const double projected2 = m_x * m_x + m_y * m_y + m_z * m_z;
    const double loaded2 = projected2 + stored_n * stored_n;
    const double m_cap = k.template of<RollingResistance>().coefficient * c.r_star * c.hertz;
    const double kept2 = loaded2 < m_cap * m_cap ? loaded2 : m_cap * m_cap;
    const double rescale = projected2 > 0 ? std::sqrt(kept2 / projected2) : 1.0;
    m_x *= rescale;
    m_y *= rescale;
    m_z *= rescale;
    h = {m_x, m_y, m_z};
    out = {m_x, m_y, m_z};
  }
};

using RollingParams = RollingResistance::Params;

}  // namespace meniscus::dem
