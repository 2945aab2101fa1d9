#pragma once
// Plain parameter structs handed to the engine (core/scene derives them from a scene file).
// SI units throughout.
#include <cstdint>
#include <optional>
#include <tuple>

#include "meniscus/dem/effect_set.hpp"
#include "meniscus/dem/effects.hpp"

namespace meniscus::dem {

struct GrainParams {
  std::uint32_t count = 0;
  double diameter_m = 0;      // mean diameter d
  double polydispersity = 0;  // relative standard deviation of d (uniform distribution)
  double density_kg_m3 = 0;
};

struct ContactParams {
  double young_modulus_pa = 0;  // the E that runs (possibly lowered for a chosen kappa)
  double poisson_ratio = 0;
  double friction = 0;       // Coulomb coefficient mu
  double damping_ratio = 0;  // zeta, fraction of critical damping (from restitution for Hertz)
  // E* = E / (2 (1 - nu^2)) for two grains of the same material (physics.md section 2).
  double effective_modulus() const {
    return young_modulus_pa / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
  }
  // Mindlin: k_t / k_n = 2 (1 - nu) / (2 - nu).
  double tangential_stiffness_ratio() const {
    return 2.0 * (1.0 - poisson_ratio) / (2.0 - poisson_ratio);
  }
};

// Which effects run: each one's parameters are present only when the scene enables it.
template <class List>
class EffectParamsOf;
template <class... Fx>
class EffectParamsOf<EffectList<Fx...>> {
 public:
  template <class T>
  std::optional<typename T::Params>& get() {
    return std::get<EffectList<Fx...>::template index_of<T>()>(params_);
  }
  template <class T>
  const std::optional<typename T::Params>& get() const {
    return std::get<EffectList<Fx...>::template index_of<T>()>(params_);
  }
  template <class T>
  bool has() const {
    return get<T>().has_value();
  }

 private:
  std::tuple<std::optional<typename Fx::Params>...> params_;
};
using EffectParams = EffectParamsOf<Effects>;

// The effects whose parameters are present.
inline EffectSet enabled_effects(const EffectParams& params) {
  EffectSet set;
  Effects::for_each([&]<class Fx>() {
    if (params.has<Fx>()) set.effects |= EffectSet::bit<Fx>();
  });
  return set;
}

enum class CellMode {
  kPressure,  // L_y moves so that sigma_yy equals the imposed normal stress
  kVolume,    // constant volume (solid fraction fixed)
};

struct ShearParams {
  CellMode mode = CellMode::kPressure;
  double shear_rate_per_s = 0;
  double normal_stress_pa = 0;  // imposed (pressure mode) or reference scale (volume mode)
  double solid_fraction = 0;    // volume mode target
};

struct IntegrationParams {
  double timestep_s = 0;
  double skin_m = 0;
  int threads = 1;
};

struct PreparationParams {
  double initial_solid_fraction = 0.3;
  double max_time_s = 0;  // cap on the preparation
  std::uint64_t seed = 1;
};

struct EngineParams {
  GrainParams grains;
  ContactParams contact;
  EffectParams effects;
  ShearParams shear;
  IntegrationParams integration;
  PreparationParams preparation;
};

}  // namespace meniscus::dem
