// The registration table of supported effect combinations, generated from the list of effects
// (effects.hpp), and the run constants.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/engine.hpp"
#include "shear_engine.hpp"

namespace meniscus::dem {

namespace {

// Effects `bits` have every effect they require.
constexpr bool requirements_met(std::uint8_t bits) {
  bool met = true;
  Effects::for_each([&]<class Fx>() {
    if (bits & EffectSet::bit<Fx>())
      Fx::Requires::for_each(
          [&]<class Needed>() { met = met && (bits & EffectSet::bit<Needed>()) != 0; });
  });
  return met;
}

// The energy audit books the dissipation of every effect of `bits`.
constexpr bool auditable(std::uint8_t bits) {
  bool all = true;
  Effects::for_each([&]<class Fx>() {
    if (bits & EffectSet::bit<Fx>()) all = all && Fx::kAuditable;
  });
  return all;
}

constexpr bool supported(EffectSet set) {
  return requirements_met(set.effects) && (!set.energy_audit || auditable(set.effects));
}

// Every supported set, each one instantiation of the engine: the combinations whose effects
// have what they require, and those of them whose effects the audit books, with the audit
// (energy book-keeping for the stability checks, not for production runs).
constexpr std::size_t kCombinations = std::size_t{1} << Effects::size;
constexpr std::size_t count_supported() {
  std::size_t count = 0;
  for (std::size_t bits = 0; bits < kCombinations; ++bits)
    for (bool audit : {false, true})
      count += supported({static_cast<std::uint8_t>(bits), audit}) ? 1 : 0;
  return count;
}
constexpr auto kSupported = [] {
  std::array<EffectSet, count_supported()> rows{};
  std::size_t r = 0;
  for (bool audit : {false, true})
    for (std::size_t bits = 0; bits < kCombinations; ++bits)
      if (const EffectSet set{static_cast<std::uint8_t>(bits), audit}; supported(set))
        rows[r++] = set;
  return rows;
}();

// Why `wanted` is not supported, from the effects' requirements and the audit's reach.
std::string why_unsupported(EffectSet wanted) {
  std::string reasons;
  auto add = [&reasons](const std::string& reason) {
    reasons += (reasons.empty() ? "" : "; ") + reason;
  };
  Effects::for_each([&]<class Fx>() {
    if (!wanted.has<Fx>()) return;
    Fx::Requires::for_each([&]<class Needed>() {
      if (!wanted.has<Needed>())
        add(std::string(Fx::kName) + " requires " + std::string(Needed::kName));
    });
    if (wanted.energy_audit && !Fx::kAuditable)
      add("the energy audit has no " + std::string(Fx::kName));
  });
  return "this combination of effects is not supported (" + reasons + ")";
}

template <std::size_t I>
std::unique_ptr<Engine> make_from_row(EffectSet wanted, const EngineParams& params,
                                      Particles& grains, const ShearBox& box) {
  if constexpr (I == kSupported.size()) {
    throw InputError("effects", why_unsupported(wanted));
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
  Effects::for_each([&]<class Fx>() {
    if (const auto& p = params.effects.get<Fx>()) k.of<Fx>() = Fx::constants(*p);
  });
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
  double range = 0.0;
  Effects::for_each([&]<class Fx>() {
    if (const auto& p = params.effects.get<Fx>()) range = std::max(range, Fx::extra_range(*p));
  });
  return range;
}

std::vector<std::string> names_of(EffectSet effects) {
  std::vector<std::string> names{"contact"};
  Effects::for_each([&]<class Fx>() {
    if (effects.has<Fx>()) names.emplace_back(Fx::kName);
  });
  return names;
}

void check_requirements(const std::function<bool(std::string_view)>& enabled) {
  Effects::for_each([&]<class Fx>() {
    if (!enabled(Fx::kName)) return;
    Fx::Requires::for_each([&]<class Needed>() {
      if (!enabled(Needed::kName))
        throw InputError("effects." + std::string(Fx::kName),
                         "requires the " + std::string(Needed::kName) + " effect (add effects." +
                             std::string(Needed::kName) + ")");
    });
  });
}

std::unique_ptr<Engine> make_engine(const EngineParams& params, Particles grains, ShearBox box,
                                    bool energy_audit) {
  EffectSet wanted = enabled_effects(params.effects);
  wanted.energy_audit = energy_audit;
  if (grains.size() != params.grains.count)
    throw InputError("grains.count", "the packing does not hold grains.count grains");
  if (!(params.integration.timestep_s > 0)) throw InputError("run.timestep_s", "must be > 0");
  if (!(params.shear.normal_stress_pa > 0))
    throw InputError("shear.normal_stress_pa", "a stress scale > 0 is needed");
  return make_from_row<0>(wanted, params, grains, box);
}

std::vector<std::string_view> effect_names_in_list() {
  std::vector<std::string_view> names;
  Effects::for_each([&]<class Fx>() { names.push_back(Fx::kName); });
  return names;
}

std::vector<EffectSet> supported_effect_sets() {
  return {kSupported.begin(), kSupported.end()};
}

}  // namespace meniscus::dem
