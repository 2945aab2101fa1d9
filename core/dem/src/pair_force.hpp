#pragma once
// One evaluator for one pair, inlined into the generic pair loop. The contact law is always on
// (Hertz + damping + Mindlin with Coulomb sliding); the effects compile in only when enabled.
#include <cmath>
#include <type_traits>

#include "capillary_pair.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/dem/capillary.hpp"
#include "meniscus/dem/viscous_bridge.hpp"
#include "pair_state.hpp"

namespace meniscus::dem {

// Run constants of the pair law (plain data; the effect fields are read only when compiled in).
struct PairConstants {
  double effective_modulus = 0;  // E*
  double tangential_ratio = 0;   // k_t / k_n
  double friction = 0;           // mu
  double two_zeta = 0;           // 2 zeta
  double dt = 0;
  // capillary
  double surface_tension_cos = 0;  // Gamma cos(theta)
  double bridge_volume = 0;
  double rupture_distance = 0;  // D0
  CapillaryLaw law = CapillaryLaw::kMaugis;
  // viscous bridge
  double viscosity = 0;
  double min_gap = 0;
  // rolling resistance
  double rolling_coefficient = 0;
};

struct PairGrains {
  double radius_i, radius_j, mass_i, mass_j;
};

// Rotates a stored tangential vector onto the plane normal to n, keeping its magnitude.
// The rescale is 1/sqrt(1 - x), x = (n.t)^2 / |t|^2 the fraction of |t|^2 that the projection
// removes. A contact turns by a tiny angle per step (x ~ 1e-10), where the series
// 1 + x/2 + 3x^2/8 is exact to below rounding (next term 5x^3/16 < 4e-19 for x < 1e-6) and saves
// a square root and a division per contact on the pair loop's longest chain.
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

// The relative velocity of the centres, given as a value or as a callable that computes it only
// for pairs that interact (most listed pairs do not).
template <typename V>
inline Vec3 relative_velocity(const V& v) {
  if constexpr (std::is_invocable_v<const V&>) {
    return v();
  } else {
    return v;
  }
}

// d = r_i - r_j (nearest image), v_rel = u_i - u_j + G d (the relative velocity of the centres),
// w_i, w_j angular velocities. A pair that does not interact gets a zero output and history, and
// the result false.
template <EffectSet E, typename V>
[[gnu::always_inline]] inline bool evaluate_pair(const PairConstants& k, const PairGrains& g,
                                                 const Vec3& d, const V& v_rel_of, const Vec3& w_i,
                                                 const Vec3& w_j, PairHistory<E>& history,
                                                 PairOutput<E>& out, PairTally& tally) {
  const double r2 = d.squaredNorm();
  const double contact = g.radius_i + g.radius_j;
  const bool touching = r2 < contact * contact;
  bool apart = !touching;
  if constexpr (E.capillary) apart = apart && !history.bonded;
  if (apart) {
    // Most listed pairs are apart: reset only what an earlier contact left behind.
    if (history.tangential_stiffness != 0) {
      if constexpr (E.energy_audit)
        tally.dissipated_j +=
            history.tangential_force.squaredNorm() / (2 * history.tangential_stiffness);
      history = PairHistory<E>{};
    }
    out = PairOutput<E>{};
    return false;
  }

  const double dist = std::sqrt(r2);
  const Vec3 n = d * (1.0 / dist);  // from j to i
  const double gap = dist - contact;
  // R* = r_i r_j / (r_i + r_j) and m* = m_i m_j / (m_i + m_j) from one division.
  const double mass_sum = g.mass_i + g.mass_j;
  const double inverse = 1.0 / (contact * mass_sum);
  const double r_star = g.radius_i * g.radius_j * mass_sum * inverse;
  const double m_star = g.mass_i * g.mass_j * contact * inverse;
  const Vec3 v_rel = relative_velocity(v_rel_of);
  const double v_n = v_rel.dot(n);

  if constexpr (E.capillary) {
    if (!touching) {
      // A bonded pair apart: the bridge acts until the rupture distance, then is gone.
      const CapillaryPairForce f = capillary_pair_force<E>(k, r_star, m_star, gap, v_n);
      if (!f.intact) {
        history = PairHistory<E>{};
        out = PairOutput<E>{};
        return false;
      }
      if constexpr (E.energy_audit) {
        if (history.tangential_stiffness > 0)  // the spring of the lost contact
          tally.dissipated_j +=
              history.tangential_force.squaredNorm() / (2 * history.tangential_stiffness);
      }
      history.tangential_force.setZero();
      history.tangential_stiffness = 0;
      if constexpr (E.rolling_resistance) history.rolling_torque.setZero();
      out = PairOutput<E>{};
      out.force = f.normal * n;
      tally.contact_stress.add_outer(out.force, d);
      if constexpr (E.energy_audit) tally.dissipated_j += f.viscous_coefficient * v_n * v_n * k.dt;
      return true;
    }
    if constexpr (E.energy_audit) {
      // Forming a bridge releases its binding energy (the hysteresis of the rheology).
      if (!history.bonded) {
        const double f0 = formulas::pair_capillary_force_max(k.surface_tension_cos, r_star);
        tally.dissipated_j -=
            capillary::bridge_energy(k.law, f0, r_star, k.bridge_volume, 0.0, k.rupture_distance) +
            f0 * gap;
      }
    }
    history.bonded = 1;  // contact forms (or keeps) the bridge
  }

  // Hertz: F_H = (4/3) E* sqrt(R*) delta^(3/2) = (2/3) k_n delta, k_n = 2 E* sqrt(R* delta).
  const double overlap = -gap;
  const double k_n = 2.0 * k.effective_modulus * std::sqrt(r_star * overlap);
  const double f_hertz = (2.0 / 3.0) * k_n * overlap;
  const double damping = k.two_zeta * std::sqrt(m_star * k_n);
  double f_normal = f_hertz - damping * v_n;
  if constexpr (E.energy_audit) tally.dissipated_j += damping * v_n * v_n * k.dt;
  if constexpr (E.capillary)
    f_normal -= formulas::pair_capillary_force_max(k.surface_tension_cos, r_star);

  // Tangential: incremental Mindlin spring carried with the contact, Coulomb cap on F_H.
  const Vec3 v_contact = v_rel - (g.radius_i * w_i + g.radius_j * w_j).cross(n);
  const Vec3 v_t = v_contact - n * v_contact.dot(n);
  Vec3& f_t = history.tangential_force;
  [[maybe_unused]] double spring_energy_before = 0;
  if constexpr (E.energy_audit) {
    if (history.tangential_stiffness > 0)
      spring_energy_before = f_t.squaredNorm() / (2 * history.tangential_stiffness);
  }
  carry_onto_plane(f_t, n);
  [[maybe_unused]] const Vec3 f_t_before = f_t;
  const double k_t = k.tangential_ratio * k_n;
  if (k_t < history.tangential_stiffness) f_t *= k_t / history.tangential_stiffness;
  history.tangential_stiffness = k_t;
  f_t -= (k_t * k.dt) * v_t;
  const double cap = k.friction * f_hertz;
  const double f_t2 = f_t.squaredNorm();
  if (f_t2 > cap * cap) f_t *= cap / std::sqrt(f_t2);
  if constexpr (E.energy_audit) {
    // Work the grains do on the spring minus what it stores: sliding (and unloading) losses.
    const double work = -0.5 * (f_t_before + f_t).dot(v_t) * k.dt;
    tally.dissipated_j += work - (f_t.squaredNorm() / (2 * k_t) - spring_energy_before);
  }

  out.force = f_normal * n + f_t;
  out.normal_cross_tangential = n.cross(f_t);

  if constexpr (E.rolling_resistance) {
    // Elastic-plastic rolling spring (Ai et al. 2011, type C): k_r = k_t R*^2, |M_r| <= mu_r R*
    // F_H.
    Vec3& m_r = history.rolling_torque;
    carry_onto_plane(m_r, n);
    const Vec3 w_rel = w_i - w_j;
    const Vec3 w_roll = w_rel - n * w_rel.dot(n);
    m_r -= (k_t * r_star * r_star * k.dt) * w_roll;
    const double m_cap = k.rolling_coefficient * r_star * f_hertz;
    const double m2 = m_r.squaredNorm();
    if (m2 > m_cap * m_cap) m_r *= m_cap / std::sqrt(m2);
    out.rolling_torque = m_r;
  }

  tally.add_contact(out.force, d, overlap, g.radius_i, g.radius_j);
  return true;
}

}  // namespace meniscus::dem
