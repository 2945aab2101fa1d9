#pragma once
// The effects a run enables, fixed at compile time: the engine is instantiated once per supported
// combination (engine_table.cpp, generated from the list in effects.hpp), so a dry scene runs a
// pair loop with no capillary code in it.
#include <cstdint>

#include "meniscus/dem/effects.hpp"

namespace meniscus::dem {

struct EffectSet {
  static_assert(Effects::size <= 8, "one bit per effect");
  std::uint8_t effects = 0;  // bit I: the I-th effect of Effects
  // Not physics: book-keeping of the energy dissipated in each contact, for the energy-balance
  // checks of the hard cases. Off in production runs, so they do not pay for it.
  bool energy_audit = false;

  template <class Fx>
  static constexpr std::uint8_t bit() {
    return static_cast<std::uint8_t>(1u << Effects::index_of<Fx>());
  }
  template <class... Fx>
  static constexpr EffectSet of() {
    return {static_cast<std::uint8_t>((0u | ... | bit<Fx>()))};
  }
  template <class Fx>
  constexpr bool has() const {
    return (effects & bit<Fx>()) != 0;
  }
  constexpr EffectSet audited() const { return {effects, true}; }
  constexpr bool operator==(const EffectSet&) const = default;
};

}  // namespace meniscus::dem
