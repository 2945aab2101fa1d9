#pragma once
// Per-pair data, shaped at compile time by the enabled effects: a dry run stores and moves only
// the Mindlin spring; a wet one adds the bridge flag; rolling resistance adds its torque spring.
#include <cstdint>
#include <type_traits>

#include "meniscus/dem/effect_set.hpp"
#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

struct Nothing {};

// A zero Vec3 where an effect needs one, Nothing where it is compiled out.
template <bool kOn>
constexpr auto zero_vector_or_nothing() {
  if constexpr (kOn) {
    return Vec3(0, 0, 0);
  } else {
    return Nothing{};
  }
}

template <EffectSet E>
struct PairHistory {
  Vec3 tangential_force{0, 0, 0};   // elastic Mindlin force on the row grain [N]
  double tangential_stiffness = 0;  // k_t at the previous step [N/m]
  [[no_unique_address]] std::conditional_t<E.rolling_resistance, Vec3, Nothing> rolling_torque =
      zero_vector_or_nothing<E.rolling_resistance>();
  [[no_unique_address]] std::conditional_t<E.capillary, std::uint8_t, Nothing> bonded{};

  // The same pair seen from the other grain.
  void flip() {
    tangential_force = -tangential_force;
    if constexpr (E.rolling_resistance) rolling_torque = -rolling_torque;
  }
};

// What the pair loop leaves for the gather: the force on the row grain i (the second grain gets
// minus it) and n x F_t, from which each grain's torque is -R n x F_t.
template <EffectSet E>
struct PairOutput {
  Vec3 force{0, 0, 0};
  Vec3 normal_cross_tangential{0, 0, 0};
  [[no_unique_address]] std::conditional_t<E.rolling_resistance, Vec3, Nothing> rolling_torque =
      zero_vector_or_nothing<E.rolling_resistance>();
};

// Sums a chunk of the pair loop hands back; reduced in chunk order so that the result does not
// depend on the number of threads.
struct PairTally {
  Tensor3 contact_stress;  // sum f_ij (x) r_ij [N m]
  double max_overlap = 0;  // [m]
  bool overlap_too_large = false;
  double dissipated_j = 0;  // this step's dissipation (energy audit only) [J]

  // A contact's share: its force on the row grain at separation d, and its overlap (an overlap
  // beyond either radius means the time step is too large for the state).
  void add_contact(const Vec3& force, const Vec3& d, double overlap, double radius_i,
                   double radius_j) {
    contact_stress.add_outer(force, d);
    if (overlap > max_overlap) max_overlap = overlap;
    if (overlap > radius_i || overlap > radius_j) overlap_too_large = true;
  }
};

}  // namespace meniscus::dem
