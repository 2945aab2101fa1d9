// The one registration table of supported effect combinations, and the run constants.
#include <array>
#include <cmath>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/engine.hpp"
#include "shear_engine.hpp"

namespace meniscus::dem {

namespace {

// Each row is one instantiation of the engine. Adding an effect: one header with its formula,
// a flag in EffectSet, its rows here.
constexpr std::array kSupported = {
    EffectSet{.capillary = false, .viscous_bridge = false, .rolling_resistance = false},
    EffectSet{.capillary = false, .viscous_bridge = false, .rolling_resistance = true},
    EffectSet{.capillary = true, .viscous_bridge = false, .rolling_resistance = false},
    EffectSet{.capillary = true, .viscous_bridge = true, .rolling_resistance = false},
    EffectSet{.capillary = true, .viscous_bridge = false, .rolling_resistance = true},
    EffectSet{.capillary = true, .viscous_bridge = true, .rolling_resistance = true},
    // Energy book-keeping for the stability checks (not for production runs).
    EffectSet{.energy_audit = true},
    EffectSet{.capillary = true, .energy_audit = true},
    EffectSet{.capillary = true, .viscous_bridge = true, .energy_audit = true},
};

template <std::size_t I>
std::unique_ptr<Engine> make_from_row(EffectSet wanted, const EngineParams& params,
                                      Particles& grains, const ShearBox& box) {
  if constexpr (I == kSupported.size()) {
    throw InputError("effects", "this combination of effects is not supported (viscous_bridge "
                                "requires capillary; the energy audit has no rolling resistance)");
  } else {
    if (wanted == kSupported[I])
      return std::make_unique<ShearEngine<kSupported[I]>>(params, std::move(grains), box);
    return make_from_row<I + 1>(wanted, params, grains, box);
  }
}

}  // namespace

PairConstants make_pair_constants(const EngineParams& params) {
  PairConstants k;
  k.effective_modulus = params.contact.effective_modulus();
  k.tangential_ratio = params.contact.tangential_stiffness_ratio();
  k.friction = params.contact.friction;
  k.two_zeta = 2.0 * params.contact.damping_ratio;
  k.dt = params.integration.timestep_s;
  if (const auto& cap = params.effects.capillary) {
    k.surface_tension_cos = cap->surface_tension_n_m * std::cos(cap->contact_angle_rad);
    k.bridge_volume = cap->bridge_volume_m3;
    k.rupture_distance = capillary::rupture_distance(cap->bridge_volume_m3, cap->contact_angle_rad);
    k.law = cap->law;
  }
  if (const auto& visc = params.effects.viscous_bridge) {
    k.viscosity = visc->viscosity_pa_s;
    k.min_gap = visc->min_gap_m;
  }
  if (const auto& roll = params.effects.rolling_resistance) k.rolling_coefficient = roll->coefficient;
  return k;
}

CellController make_cell_controller(const EngineParams& params) {
  CellController c;
  c.mode = params.shear.mode;
  c.target_stress_pa = params.shear.normal_stress_pa;
  c.target_solid_fraction = params.shear.solid_fraction;
  const double sigma = params.shear.normal_stress_pa;
  c.inertial_time_s = params.grains.diameter_m * std::sqrt(params.grains.density_kg_m3 / sigma);
  c.density_kg_m3 = params.grains.density_kg_m3;
  c.approach_rate = 0.05 / c.inertial_time_s;
  c.max_rate = 0.5 / c.inertial_time_s;
  return c;
}

double interaction_range(const EngineParams& params) {
  if (const auto& cap = params.effects.capillary)
    return capillary::rupture_distance(cap->bridge_volume_m3, cap->contact_angle_rad);
  return 0.0;
}

std::vector<std::string> names_of(EffectSet effects) {
  std::vector<std::string> names{"contact"};
  if (effects.capillary) names.emplace_back("capillary");
  if (effects.viscous_bridge) names.emplace_back("viscous_bridge");
  if (effects.rolling_resistance) names.emplace_back("rolling_resistance");
  return names;
}

std::unique_ptr<Engine> make_engine(const EngineParams& params, Particles grains, ShearBox box,
                                    bool energy_audit) {
  const EffectSet wanted{.capillary = params.effects.capillary.has_value(),
                         .viscous_bridge = params.effects.viscous_bridge.has_value(),
                         .rolling_resistance = params.effects.rolling_resistance.has_value(),
                         .energy_audit = energy_audit};
  if (grains.size() != params.grains.count)
    throw InputError("grains.count", "the packing does not hold grains.count grains");
  if (!(params.integration.timestep_s > 0)) throw InputError("run.timestep_s", "must be > 0");
  if (!(params.shear.normal_stress_pa > 0))
    throw InputError("shear.normal_stress_pa", "a stress scale > 0 is needed");
  return make_from_row<0>(wanted, params, grains, box);
}

std::vector<EffectSet> supported_effect_sets() {
  return {kSupported.begin(), kSupported.end()};
}

}  // namespace meniscus::dem
