#pragma once
// A compile-time list of effect types (effects.hpp holds the engine's one list), and the pieces
// that are generated from it rather than written per effect or per combination of effects.
// An effect type (effects/*.hpp) carries:
//   kName                 its name in scenes, summaries and the accuracy model (<name>_cost_factor)
//   Params                its parameters (SI), present in EffectParams when the scene enables it
//   Requires              the effects it needs (an EffectList)
//   kAuditable            whether the energy audit books its dissipation
//   kCostFactor           its shipped cost factor for core/accuracy (x the dry cost)
//   extra_range(params)   its neighbour range beyond contact [m]
//   Constants, constants(params)  its run constants, from the engine's parameters
// and optionally, per pair: History (with flip()), Output (with couple()), and the terms the pair
// evaluator calls (pair_force.hpp): holds_apart, apart_force, lose_contact, touch,
// contact_normal, contact_couple, add_stored_energy. holds_apart, apart_force and contact_normal
// run inside the batch loops (contact_batch.hpp), as does contact_couple (on a
// ContactCoupleInput and its History and Output), which the compiler vectorises only when they
// have no branch: an apart_force computes its term for every bonded pair apart, whether the bridge
// is intact or not (a ruptured pair's force is discarded), and chooses by select (?:), not by an
// early return. apart_force(k, r_star, gap, f) reads a bridge's geometry alone;
// apart_force(k, r_star, m_star, gap, v_n, f) its motion too (only then are the bridges'
// velocities gathered).
#include <cstddef>
#include <tuple>
#include <type_traits>

// On a lambda: inlined into its caller even in the long pair loop, where the inliner's budget
// would otherwise leave the loop's own small calls (Tensor3::add_outer) out of line.
#define MENISCUS_INLINE __attribute__((always_inline))

namespace meniscus::dem {

template <class... Fx>
struct EffectList {
  static constexpr std::size_t size = sizeof...(Fx);

  // f.template operator()<Fx>() for each effect, in list order.
  template <class F>
  [[gnu::always_inline]] static constexpr void for_each(F&& f) {
    (f.template operator()<Fx>(), ...);
  }

  template <std::size_t I>
  using at = std::tuple_element_t<I, std::tuple<Fx...>>;

  template <class T>
  static constexpr bool contains = (std::is_same_v<T, Fx> || ...);

  // The position of T in the list.
  template <class T>
  static constexpr std::size_t index_of() {
    static_assert(contains<T>, "not an effect of this list");
    std::size_t i = 0, found = 0;
    ((std::is_same_v<T, Fx> ? (found = i, ++i) : ++i), ...);
    return found;
  }
};

// The force of a bridge between two grains that are apart, as the effects' apart_force terms
// build it in list order; meaningful only when intact.
struct ApartForce {
  bool intact = false;
  double normal = 0;               // along n (from j to i); negative = attraction
  double viscous_coefficient = 0;  // c in F_v = -c v_n
};

// What an effect's contact couple reads of a touching pair, on one lane of the batch loop (or in
// the one-pair evaluator): the normal n (from j to i), the relative angular velocity w_i - w_j,
// the tangential stiffness k_t, R* and the Hertz force.
struct ContactCoupleInput {
  double n_x, n_y, n_z;
  double w_x, w_y, w_z;
  double tangential_stiffness, r_star, hertz;
};

}  // namespace meniscus::dem
