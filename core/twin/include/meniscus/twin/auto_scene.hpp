#pragma once
// The simulation the twin submits by itself when no simulation covers an experiment's state:
// the sample's grains and liquid at the experiment's (I, P*), sized by an accuracy preset.
#include <optional>
#include <string>
#include <string_view>

#include "meniscus/twin/steady_point.hpp"
#include "meniscus/v1/lab.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::twin {

struct LiquidDescription {
  std::string name;
  double surface_tension_n_m = 0;
  double viscosity_pa_s = 0;
  double contact_angle_deg = 0;
};

// What the sample file says (examples/samples/*.json), plus the elastic data it does not carry.
struct SampleDescription {
  std::string name;
  double grain_diameter_m = 0;
  double grain_diameter_std_over_mean = 0;
  double grain_density_kg_m3 = 0;
  double intergranular_friction = 0;
  std::optional<LiquidDescription> liquid;
  double liquid_content = 0;
  // Polystyrene by default (the lab's beads); simulations lower E to the preset's kappa anyway.
  double young_modulus_pa = 3.4e9;
  double poisson_ratio = 0.35;
  double restitution = 0.5;
};

MaterialKey material_of(const SampleDescription& sample);
// The sample file (protobuf JSON of meniscus.v1.Sample) as the twin describes it.
SampleDescription sample_description(const v1::Sample& sample);

struct TargetState {
  double inertial_number = 0;
  std::optional<double> reduced_pressure;  // wet
  std::optional<double> normal_stress_pa;  // dry (or wet, when P* is not given)
};

// quick: a few hundred grains and strain ~2.5 at kappa 1e3 (about a minute on one core at
// I ~ 1e-2); standard: a thousand grains, strain 6, kappa 1e4.
enum class AccuracyPreset { kQuick, kStandard };
std::optional<AccuracyPreset> parse_accuracy_preset(std::string_view text);
std::string_view accuracy_preset_name(AccuracyPreset preset);

// The sample's grains, material and liquid as a scene: no state, no knobs (grains.count,
// material.stiffness_level, run), unchecked (auto_simulation_scene and plan_run check).
v1::Scene sample_scene(const SampleDescription& sample);
// The preset's knobs written into a scene: grains.count, material.stiffness_level and run.
void apply_preset_knobs(v1::Scene& scene, AccuracyPreset preset);

// Throws InputError naming the field when the sample or the state cannot make a scene.
v1::Scene auto_simulation_scene(const SampleDescription& sample, const TargetState& state,
                                AccuracyPreset preset);

}  // namespace meniscus::twin
