#pragma once
// One evaluator for one pair, inlined into the generic pair loop. The contact law is always on
// (Hertz + damping + Mindlin with Coulomb sliding); the effects compile in only when enabled, each
// through the terms its type defines (effect_list.hpp), called in the order of the list.
#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "meniscus/dem/carry_onto_plane.hpp"
#include "meniscus/dem/effects.hpp"
#include "pair_state.hpp"

namespace meniscus::dem {

template <class List>
struct EffectConstantsOf;
template <class... Fx>
struct EffectConstantsOf<EffectList<Fx...>> {
  using type = std::tuple<typename Fx::Constants...>;
};

// Run constants of the pair law (plain data; an effect's are read only when it is compiled in).
struct PairConstants {
  double effective_modulus = 0;  // E*
  double tangential_ratio = 0;   // k_t / k_n
  double friction = 0;           // mu
  double two_zeta = 0;           // 2 zeta
  double dt = 0;
  EffectConstantsOf<Effects>::type effects;

  template <class Fx>
  typename Fx::Constants& of() {
    return std::get<Effects::index_of<Fx>()>(effects);
  }
  template <class Fx>
  const typename Fx::Constants& of() const {
    return std::get<Effects::index_of<Fx>()>(effects);
  }
};

struct PairGrains {
  double radius_i, radius_j, mass_i, mass_j;
};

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

// The effects' terms the evaluator calls, where an effect defines them.
template <class Fx>
concept HoldsApart = requires(const typename Fx::History& h) {
  Fx::holds_apart(h);
};
// An apart term reads the bridge's geometry alone, or its motion too (the reduced mass and the
// normal velocity): only a law with a term of the second kind gathers the velocities of bridges.
template <class Fx>
concept HasApartForce = requires(const PairConstants& k, double x, ApartForce& f) {
  Fx::apart_force(k, x, x, f);
};
template <class Fx>
concept HasApartMotionForce = requires(const PairConstants& k, double x, ApartForce& f) {
  Fx::apart_force(k, x, x, x, x, f);
};
template <class Fx>
concept LosesContact = requires(typename Fx::History& h) {
  Fx::lose_contact(h);
};
template <class Fx>
concept Touches = requires {
  &Fx::template touch<false, PairConstants>;
};
template <class Fx>
concept HasContactNormal = requires {
  &Fx::template contact_normal<PairConstants>;
};
template <class Fx>
concept HasContactCouple = requires {
  &Fx::template contact_couple<PairConstants>;
};

// Whether an effect of E keeps a pair interacting while its grains are apart (a bridge).
template <EffectSet E>
inline constexpr bool kHoldsApart = any_effect_of<E>([]<class Fx>() { return HoldsApart<Fx>; });

[[gnu::always_inline]] inline ContactCoupleInput couple_input(const Vec3& n, const Vec3& w_rel,
                                                              double k_t, double r_star,
                                                              double f_hertz) {
  return {n.x(), n.y(), n.z(), w_rel.x(), w_rel.y(), w_rel.z(), k_t, r_star, f_hertz};
}

// Whether an effect of E keeps the pair interacting while its grains are apart (a bridge holds).
template <EffectSet E>
[[gnu::always_inline]] inline bool held_apart(const PairHistory<E>& history) {
  bool held = false;
  for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (HoldsApart<Fx>) held = held || Fx::holds_apart(history.template of<Fx>());
  });
  return held;
}

// Whether an apart term of E reads the motion of the bridge (m*, v_n).
template <EffectSet E>
inline constexpr bool kApartNeedsMotion = any_effect_of<E>([]<class Fx>() {
  return HasApartMotionForce<Fx>;
});

// The force between two bonded grains apart (0 < gap), from the effects' apart terms in order
// (m* and v_n are read only when kApartNeedsMotion<E>).
template <EffectSet E>
[[gnu::always_inline]] inline ApartForce apart_force(const PairConstants& k, double r_star,
                                                     double m_star, double gap, double v_n) {
  ApartForce f;
  for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (HasApartForce<Fx>) Fx::apart_force(k, r_star, gap, f);
    if constexpr (HasApartMotionForce<Fx>) Fx::apart_force(k, r_star, m_star, gap, v_n, f);
  });
  return f;
}

// What a listed pair is in a step: free (no force), touching, or apart and held by a bridge. The
// pair loop sums the forces of touching pairs and of bridges apart (pair_sweep.hpp).
enum class Interaction : std::uint8_t { kNone, kContact, kBridge };

// d = r_i - r_j (nearest image), v_rel = u_i - u_j + G d (the relative velocity of the centres),
// w_i, w_j angular velocities. A pair that does not interact gets a zero output and history, and
// the result kNone.
template <EffectSet E, typename V>
[[gnu::always_inline]] inline Interaction evaluate_pair(const PairConstants& k, const PairGrains& g,
                                                        const Vec3& d, const V& v_rel_of,
                                                        const Vec3& w_i, const Vec3& w_j,
                                                        PairHistory<E>& history, PairOutput<E>& out,
                                                        PairTally& tally) {
  const double r2 = d.squaredNorm();
  const double contact = g.radius_i + g.radius_j;
  const bool touching = r2 < contact * contact;
  if (!touching && !held_apart<E>(history)) {
    if constexpr (E.energy_audit) {
      if (history.tangential_stiffness != 0)  // the spring of the lost contact
        tally.dissipated_j +=
            history.tangential_force.squaredNorm() / (2 * history.tangential_stiffness);
    }
    history.forget_contact();
    out = PairOutput<E>{};
    return Interaction::kNone;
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

  if constexpr (kHoldsApart<E>) {
    if (!touching) {
      // A bonded pair apart: the bridge acts until the rupture distance, then is gone.
      const ApartForce f = apart_force<E>(k, r_star, m_star, gap, v_n);
      if (!f.intact) {
        history = PairHistory<E>{};
        out = PairOutput<E>{};
        return Interaction::kNone;
      }
      if constexpr (E.energy_audit) {
        if (history.tangential_stiffness > 0)  // the spring of the lost contact
          tally.dissipated_j +=
              history.tangential_force.squaredNorm() / (2 * history.tangential_stiffness);
      }
      history.tangential_force.setZero();
      history.tangential_stiffness = 0;
      for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
        if constexpr (LosesContact<Fx>) Fx::lose_contact(history.template of<Fx>());
      });
      out = PairOutput<E>{};
      out.force = f.normal * n;
      tally.add_bridge(out.force, d);
      if constexpr (E.energy_audit) tally.dissipated_j += f.viscous_coefficient * v_n * v_n * k.dt;
      return Interaction::kBridge;
    }
  }
  for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (Touches<Fx>)
      Fx::template touch<E.energy_audit>(k, r_star, gap, history.template of<Fx>(),
                                         tally.dissipated_j);
  });

  // Hertz: F_H = (4/3) E* sqrt(R*) delta^(3/2) = (2/3) k_n delta, k_n = 2 E* sqrt(R* delta).
  const double overlap = -gap;
  const double k_n = 2.0 * k.effective_modulus * std::sqrt(r_star * overlap);
  const double f_hertz = (2.0 / 3.0) * k_n * overlap;
  const double damping = k.two_zeta * std::sqrt(m_star * k_n);
  double f_normal = f_hertz - damping * v_n;
  if constexpr (E.energy_audit) tally.dissipated_j += damping * v_n * v_n * k.dt;
  for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (HasContactNormal<Fx>) Fx::contact_normal(k, r_star, f_normal);
  });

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

  for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (HasContactCouple<Fx>)
      Fx::contact_couple(k, couple_input(n, w_i - w_j, k_t, r_star, f_hertz),
                         history.template of<Fx>(), out.template of<Fx>());
  });

  tally.add_contact(out.force, d, overlap, g.radius_i, g.radius_j);
  return Interaction::kContact;
}

}  // namespace meniscus::dem
