#pragma once
// The effects the engine knows, in the order their terms are applied. Adding an effect: its
// header in effects/, its line here (effect_list.hpp says what the type carries).
#include "meniscus/dem/effect_list.hpp"
#include "meniscus/dem/effects/capillary.hpp"
#include "meniscus/dem/effects/rolling_resistance.hpp"
#include "meniscus/dem/effects/viscous_bridge.hpp"

namespace meniscus::dem {

using Effects = EffectList<Capillary, ViscousBridge, RollingResistance>;

}  // namespace meniscus::dem
