#pragma once
// The effects a run enables, fixed at compile time: the engine is instantiated once per supported
// combination (see engine_table.cpp), so a dry scene runs a pair loop with no capillary code in it.

namespace meniscus::dem {

struct EffectSet {
  bool capillary = false;
  bool viscous_bridge = false;
  bool rolling_resistance = false;
  // Not physics: book-keeping of the energy dissipated in each contact, for the energy-balance
  // checks of the hard cases. Off in production runs, so they do not pay for it.
  bool energy_audit = false;
  constexpr bool operator==(const EffectSet&) const = default;
};

}  // namespace meniscus::dem
