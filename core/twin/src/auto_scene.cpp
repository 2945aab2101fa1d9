#include "meniscus/twin/auto_scene.hpp"

#include <cmath>
#include <cstdio>

#include "meniscus/common/error.hpp"

namespace meniscus::twin {
namespace {

struct PresetNumbers {
  unsigned grains;
  double strain;
  double stiffness_level;
  double timestep_fraction;
  double sample_every_strain;
};

PresetNumbers numbers_of(AccuracyPreset preset) {
  switch (preset) {
    case AccuracyPreset::kQuick:
      return {400, 2.5, 1e3, 0.05, 0.02};
    case AccuracyPreset::kStandard:
      return {1000, 6.0, 1e4, 0.05, 0.02};
  }
  return {400, 2.5, 1e3, 0.05, 0.02};
}

void require_positive(double value, const char* field) {
  if (!(value > 0) || !std::isfinite(value)) throw InputError(field, "must be positive");
}

std::string state_label(const TargetState& state) {
  char text[96];
  if (state.reduced_pressure)
    std::snprintf(text, sizeof text, "I = %.3g, P* = %.3g", state.inertial_number,
                  *state.reduced_pressure);
  else
    std::snprintf(text, sizeof text, "I = %.3g, sigma_n = %.3g Pa", state.inertial_number,
                  state.normal_stress_pa.value_or(0));
  return text;
}

}  // namespace

MaterialKey material_of(const SampleDescription& sample) {
  MaterialKey key;
  key.friction = sample.intergranular_friction;
  key.diameter_m = sample.grain_diameter_m;
  key.density_kg_m3 = sample.grain_density_kg_m3;
  if (sample.liquid && sample.liquid_content > 0) {
    key.liquid_content = sample.liquid_content;
    key.surface_tension_n_m = sample.liquid->surface_tension_n_m;
  }
  return key;
}

std::optional<AccuracyPreset> parse_accuracy_preset(std::string_view text) {
  if (text == "quick") return AccuracyPreset::kQuick;
  if (text == "standard") return AccuracyPreset::kStandard;
  return std::nullopt;
}

std::string_view accuracy_preset_name(AccuracyPreset preset) {
  return preset == AccuracyPreset::kQuick ? "quick" : "standard";
}

SampleDescription sample_description(const v1::Sample& sample) {
  SampleDescription s;
  s.name = sample.name();
  s.grain_diameter_m = sample.grain_diameter_m();
  s.grain_diameter_std_over_mean = sample.grain_diameter_std_over_mean();
  s.grain_density_kg_m3 = sample.grain_density_kg_m3();
  s.intergranular_friction = sample.intergranular_friction();
  if (sample.has_liquid()) {
    const auto& l = sample.liquid();
    s.liquid = LiquidDescription{l.name(), l.surface_tension_n_m(), l.viscosity_pa_s(),
                                 l.contact_angle_deg()};
  }
  s.liquid_content = sample.liquid_content();
  return s;
}

v1::Scene sample_scene(const SampleDescription& sample) {
  v1::Scene scene;
  auto& grains = *scene.mutable_grains();
  grains.set_diameter_m(sample.grain_diameter_m);
  grains.set_polydispersity(sample.grain_diameter_std_over_mean);
  grains.set_density_kg_m3(sample.grain_density_kg_m3);

  auto& material = *scene.mutable_material();
  material.set_young_modulus_pa(sample.young_modulus_pa);
  material.set_poisson_ratio(sample.poisson_ratio);
  material.set_friction(sample.intergranular_friction);
  material.set_restitution(sample.restitution);

  if (sample.liquid && sample.liquid_content > 0) {
    auto& capillary = *scene.mutable_effects()->mutable_capillary();
    capillary.set_surface_tension_n_m(sample.liquid->surface_tension_n_m);
    capillary.set_contact_angle_deg(sample.liquid->contact_angle_deg);
    capillary.set_liquid_content(sample.liquid_content);
  }
  return scene;
}

void apply_preset_knobs(v1::Scene& scene, AccuracyPreset preset) {
  const PresetNumbers numbers = numbers_of(preset);
  scene.mutable_grains()->set_count(numbers.grains);
  scene.mutable_material()->set_stiffness_level(numbers.stiffness_level);
  auto& run = *scene.mutable_run();
  run.set_strain(numbers.strain);
  run.set_timestep_fraction(numbers.timestep_fraction);
  run.set_seed(1);
  run.set_sample_every_strain(numbers.sample_every_strain);
}

v1::Scene auto_simulation_scene(const SampleDescription& sample, const TargetState& state,
                                AccuracyPreset preset) {
  require_positive(sample.grain_diameter_m, "grain_diameter_m");
  require_positive(sample.grain_density_kg_m3, "grain_density_kg_m3");
  if (!(sample.intergranular_friction >= 0))
    throw InputError("intergranular_friction", "must be zero or positive");
  require_positive(state.inertial_number, "inertial_number");
  const bool wet = sample.liquid && sample.liquid_content > 0;
  if (wet) require_positive(sample.liquid->surface_tension_n_m, "liquid.surface_tension_n_m");
  if (!state.reduced_pressure && !state.normal_stress_pa)
    throw InputError("normal_stress_pa", "the state needs P* or sigma_n");
  if (!wet && !state.normal_stress_pa)
    throw InputError("normal_stress_pa", "a dry state needs sigma_n");

  v1::Scene scene = sample_scene(sample);
  scene.set_name("auto " + std::string(accuracy_preset_name(preset)) + ": " + sample.name + ", " +
                 state_label(state));
  apply_preset_knobs(scene, preset);

  auto& shear = *scene.mutable_shear();
  shear.set_inertial_number(state.inertial_number);
  if (wet && state.reduced_pressure)
    shear.set_reduced_pressure(*state.reduced_pressure);
  else
    shear.set_normal_stress_pa(*state.normal_stress_pa);
  return scene;
}

}  // namespace meniscus::twin
