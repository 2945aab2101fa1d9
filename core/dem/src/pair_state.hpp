#pragma once
// Per-pair data, shaped at compile time by the enabled effects: a dry run stores and moves only
// the Mindlin spring; each enabled effect adds its History (and Output) in one slot of its own,
// an empty member otherwise. Generated from the list of effects (effects.hpp).
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "meniscus/dem/effect_set.hpp"
#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

// The same effects with an effect of the list: each in order, those of E only.
template <EffectSet E, class F>
[[gnu::always_inline]] constexpr void for_each_effect_of(F&& f) {
  Effects::for_each([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (E.template has<Fx>()) f.template operator()<Fx>();
  });
}

// Whether an effect of E satisfies test<Fx>() (a compile-time property of its type).
template <EffectSet E, class Test>
constexpr bool any_effect_of(Test&& test) {
  bool any = false;
  for_each_effect_of<E>([&]<class Fx>() { any = any || test.template operator()<Fx>(); });
  return any;
}

template <class Fx>
concept HasHistory = requires {
  typename Fx::History;
};
template <class Fx>
concept HasOutput = requires {
  typename Fx::Output;
};

// Slot I of a pair's record: the History (or Output) of the I-th effect when E enables it and it
// has one, else an empty member of a type of its own (so that empty slots take no room).
template <std::size_t I>
struct EmptySlot {
  void flip() {}
};
template <class Fx>
using HistoryOf = typename Fx::History;
template <class Fx>
using OutputOf = typename Fx::Output;
template <EffectSet E, std::size_t I, template <class> class Part>
constexpr auto slot_value() {
  if constexpr (I < Effects::size) {
    using Fx = typename Effects::template at<I>;
    if constexpr (requires { typename Part<Fx>; } && E.template has<Fx>()) {
      return Part<Fx>{};
    } else {
      return EmptySlot<I>{};
    }
  } else {
    return EmptySlot<I>{};
  }
}

// Eight slots, one per possible effect (EffectSet has eight bits); plain members, so that the
// records stay standard layout (checkpoints copy them as bytes).
template <template <EffectSet, std::size_t> class Slot, EffectSet E>
struct EffectSlots {
  [[no_unique_address]] typename Slot<E, 0>::type s0{};
  [[no_unique_address]] typename Slot<E, 1>::type s1{};
  [[no_unique_address]] typename Slot<E, 2>::type s2{};
  [[no_unique_address]] typename Slot<E, 3>::type s3{};
  [[no_unique_address]] typename Slot<E, 4>::type s4{};
  [[no_unique_address]] typename Slot<E, 5>::type s5{};
  [[no_unique_address]] typename Slot<E, 6>::type s6{};
  [[no_unique_address]] typename Slot<E, 7>::type s7{};
};

template <std::size_t I, class Slots>
constexpr auto& slot(Slots& s) {
  return std::get<I>(std::tie(s.s0, s.s1, s.s2, s.s3, s.s4, s.s5, s.s6, s.s7));
}

template <EffectSet E, std::size_t I>
struct HistorySlot {
  using type = decltype(slot_value<E, I, HistoryOf>());
};
template <EffectSet E, std::size_t I>
struct OutputSlot {
  using type = decltype(slot_value<E, I, OutputOf>());
};

// A pair record's effect part (its member `effects`): of<Fx>() is effect Fx's slot.
template <class Record>
struct EffectAccess {
  template <class Fx>
  auto& of() {
    return slot<Effects::index_of<Fx>()>(static_cast<Record&>(*this).effects);
  }
  template <class Fx>
  const auto& of() const {
    return slot<Effects::index_of<Fx>()>(static_cast<const Record&>(*this).effects);
  }
};

template <EffectSet E>
struct PairHistory : EffectAccess<PairHistory<E>> {
  Vec3 tangential_force{0, 0, 0};   // elastic Mindlin force on the row grain [N]
  double tangential_stiffness = 0;  // k_t at the previous step [N/m]
  [[no_unique_address]] EffectSlots<HistorySlot, E> effects;

  // A listed pair apart and unbonded: reset what an earlier contact left behind (most such
  // pairs have nothing to reset).
  void forget_contact() {
    if (tangential_stiffness != 0) *this = PairHistory{};
  }

  // The same pair seen from the other grain.
  void flip() {
    tangential_force = -tangential_force;
    for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
      if constexpr (HasHistory<Fx>) this->template of<Fx>().flip();
    });
  }
};

// What the pair loop leaves for the gather: the force on the row grain i (the second grain gets
// minus it), n x F_t, from which each grain's torque is -R n x F_t, and the effects' outputs.
template <EffectSet E>
struct PairOutput : EffectAccess<PairOutput<E>> {
  Vec3 force{0, 0, 0};
  Vec3 normal_cross_tangential{0, 0, 0};
  [[no_unique_address]] EffectSlots<OutputSlot, E> effects;
};

// Whether an effect of E leaves a couple (a torque on the row grain, minus it on the second).
template <EffectSet E>
inline constexpr bool kHasCouple = any_effect_of<E>([]<class Fx>() { return HasOutput<Fx>; });

// visit(couple) for each couple of an output, in effect order.
template <EffectSet E, class Visit>
inline void for_each_couple(const PairOutput<E>& out, Visit&& visit) {
  for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
    if constexpr (HasOutput<Fx>) visit(out.template of<Fx>().couple());
  });
}

static_assert(sizeof(PairHistory<EffectSet{}>) == sizeof(Vec3) + sizeof(double),
              "a dry pair carries the Mindlin spring only");
static_assert(sizeof(PairOutput<EffectSet{}>) == 2 * sizeof(Vec3));
static_assert(std::is_standard_layout_v<PairHistory<EffectSet{0xff}>>,
              "checkpoints copy the histories as bytes");

// Sums a chunk of the pair loop hands back; reduced in chunk order so that the result does not
// depend on the number of threads.
struct PairTally {
  // sum f_ij (x) r_ij [N m], of the touching pairs and of the bridges apart, each sum in pair
  // order (the pair loop sums the two kinds apart, pair_sweep.hpp).
  Tensor3 contact_stress, bridge_stress;
  double max_overlap = 0;  // [m]
  bool overlap_too_large = false;
  double dissipated_j = 0;  // this step's dissipation (energy audit only) [J]

  // A contact's share: its force on the row grain at separation d, and its overlap (an overlap
  // beyond either radius means the time step is too large for the state).
  [[gnu::always_inline]] void add_contact(const Vec3& force, const Vec3& d, double overlap,
                                          double radius_i, double radius_j) {
    contact_stress.add_outer(force, d);
    if (overlap > max_overlap) max_overlap = overlap;
    if (overlap > radius_i || overlap > radius_j) overlap_too_large = true;
  }
  // A bridge's share: its force on the row grain at separation d.
  [[gnu::always_inline]] void add_bridge(const Vec3& force, const Vec3& d) {
    bridge_stress.add_outer(force, d);
  }
};

}  // namespace meniscus::dem
