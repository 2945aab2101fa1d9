#pragma once
// The effects a run enables, fixed at compile time: the engine is instantiated once per supported
// combination (see engine_table.cpp), so a dry scene runs a pair loop with no capillary code in it.

namespace meniscus::dem {

struct EffectSet {
  bool capillary = false;
  bool viscous_bridge = false;
  bool rolling_resistance = false;
  constexpr bool operator==(const EffectSet&) const = default;
};

}  // namespace meniscus::dem
