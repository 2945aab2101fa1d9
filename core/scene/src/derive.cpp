#include "meniscus/scene/derive.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/dem/capillary.hpp"
#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/restitution.hpp"

namespace meniscus::scene {

namespace {

// Bounds outside which a scene describes no granular material and the numbers lose their meaning
// (an overflowing mass, a time step no clock resolves): grains from 0.1 um (below, Brownian motion
// and surface forces that the model lacks take over) to 1 m; densities from aerogels to beyond
// osmium; confinement up to 10 GPa, above the crushing strength of any grain.
constexpr double kMinDiameterM = 1e-7;
constexpr double kMaxDiameterM = 1.0;
constexpr double kMinDensityKgM3 = 1.0;
constexpr double kMaxDensityKgM3 = 1e5;
constexpr double kMaxNormalStressPa = 1e10;
// Liquids: molten metals reach a surface tension of ~2 N/m; above 1e6 Pa s (pitch, bitumen) a
// "liquid" bridge is a solid over any sheared run.
constexpr double kMaxSurfaceTensionNM = 10.0;
constexpr double kMaxViscosityPaS = 1e6;
// Stiffness levels, given or from the Young modulus: below 10 the grains overlap by ~d/10 under
// the confinement; above 1e9 (kappa of steel at 0.01 Pa) the steps per strain grow out of reach.
constexpr double kMinStiffnessLevel = 10.0;
constexpr double kMaxStiffnessLevel = 1e9;

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A required, finite number.
double require(bool present, double value, const char* field, const char* what) {
  if (!present) throw InputError(field, std::string("is required (") + what + ")");
  if (!std::isfinite(value)) throw InputError(field, "must be a finite number");
  return value;
}
void check_positive(double v, const char* field) {
  if (!(v > 0)) throw InputError(field, "must be > 0 (got " + number(v) + ")");
}
// A required number > 0.
double require_positive(bool present, double value, const char* field, const char* what) {
  check_positive(require(present, value, field, what), field);
  return value;
}
void check_range(double v, double lo, double hi, const char* field, bool lo_open = false) {
  if (!std::isfinite(v) || v > hi || v < lo || (lo_open && v == lo))
    throw InputError(field, "must be in " + std::string(lo_open ? "(" : "[") + number(lo) + ", " +
                                number(hi) + "] (got " + number(v) + ")");
}

void plan_grains(const v1::Grains& g, dem::GrainParams& out) {
  out.count = static_cast<std::uint32_t>(
      require(g.has_count(), g.count(), "grains.count", "number of grains"));
  if (out.count < 50 || out.count > 5'000'000)
    throw InputError("grains.count", "must be in [50, 5000000] (got " + number(out.count) + ")");
  out.diameter_m =
      require_positive(g.has_diameter_m(), g.diameter_m(), "grains.diameter_m", "metres");
  check_range(out.diameter_m, kMinDiameterM, kMaxDiameterM, "grains.diameter_m");
  out.polydispersity = g.has_polydispersity() ? g.polydispersity() : 0.0;
  check_range(out.polydispersity, 0.0, 0.5, "grains.polydispersity");
  out.density_kg_m3 =
      require_positive(g.has_density_kg_m3(), g.density_kg_m3(), "grains.density_kg_m3", "kg/m^3");
  check_range(out.density_kg_m3, kMinDensityKgM3, kMaxDensityKgM3, "grains.density_kg_m3");
}

// The contact law; the Young modulus may still be replaced by a stiffness level (plan_stiffness).
void plan_material(const v1::Material& mat, dem::ContactParams& out) {
  out.young_modulus_pa = require_positive(mat.has_young_modulus_pa(), mat.young_modulus_pa(),
                                          "material.young_modulus_pa", "Pa");
  out.poisson_ratio =
      require(mat.has_poisson_ratio(), mat.poisson_ratio(), "material.poisson_ratio", "-");
  check_range(out.poisson_ratio, 0.0, 0.49, "material.poisson_ratio");
  out.friction = require(mat.has_friction(), mat.friction(), "material.friction", "-");
  check_range(out.friction, 0.0, 10.0, "material.friction");
  if (mat.has_restitution() == mat.has_damping_ratio())
    throw InputError("material.restitution",
                     "give either restitution or damping_ratio (exactly one)");
  if (mat.has_restitution()) {
    check_range(mat.restitution(), 0.001, 1.0, "material.restitution");
    out.damping_ratio = dem::hertz_damping_ratio(mat.restitution());
  } else {
    check_range(mat.damping_ratio(), 0.0, 5.0, "material.damping_ratio");
    out.damping_ratio = mat.damping_ratio();
  }
}

// The bridge, and the plan's F0 and D0 for the mean diameter d.
void plan_capillary(const v1::Capillary& c, double d, RunPlan& plan) {
  dem::CapillaryParams cap;
  cap.surface_tension_n_m = require_positive(c.has_surface_tension_n_m(), c.surface_tension_n_m(),
                                             "effects.capillary.surface_tension_n_m", "N/m");
  check_range(cap.surface_tension_n_m, 0.0, kMaxSurfaceTensionNM,
              "effects.capillary.surface_tension_n_m", true);
  const double angle_deg = c.has_contact_angle_deg() ? c.contact_angle_deg() : 0.0;
  check_range(angle_deg, 0.0, 89.0, "effects.capillary.contact_angle_deg");
  cap.contact_angle_rad = angle_deg * kPi / 180.0;
  if (c.has_liquid_content() == c.has_bridge_volume_m3())
    throw InputError("effects.capillary.liquid_content",
                     "give either liquid_content or bridge_volume_m3 (exactly one)");
  if (c.has_bridge_volume_m3()) {
    check_positive(c.bridge_volume_m3(), "effects.capillary.bridge_volume_m3");
    cap.bridge_volume_m3 = c.bridge_volume_m3();
  } else {
    check_range(c.liquid_content(), 0.0, 0.2, "effects.capillary.liquid_content", true);
    const double z_ref = c.has_bridges_per_grain() ? c.bridges_per_grain() : 6.0;
    check_range(z_ref, 1.0, 14.0, "effects.capillary.bridges_per_grain");
    cap.bridge_volume_m3 = formulas::bridge_volume(c.liquid_content(), d, z_ref);
  }
  const std::string law = c.has_law() ? c.law() : "maugis";
  if (law == "maugis") {
    cap.law = dem::CapillaryLaw::kMaugis;
  } else if (law == "willett") {
    cap.law = dem::CapillaryLaw::kWillett;
  } else {
    throw InputError("effects.capillary.law",
                     "must be \"maugis\" or \"willett\" (got \"" + printable(law) + "\")");
  }
  plan.engine.effects.get<dem::Capillary>() = cap;
  plan.capillary_force_n =
      formulas::capillary_force_max(d, cap.surface_tension_n_m, cap.contact_angle_rad);
  plan.rupture_distance_m =
      dem::capillary::rupture_distance(cap.bridge_volume_m3, cap.contact_angle_rad);
  if (*plan.rupture_distance_m > 0.5 * d)
    throw InputError("effects.capillary",
                     "the rupture distance exceeds d/2: the bridge volume "
                     "is beyond the pendular regime");
}

dem::ViscousBridgeParams plan_viscous_bridge(const v1::ViscousBridge& v, double d) {
  dem::ViscousBridgeParams visc;
  visc.viscosity_pa_s = require_positive(v.has_viscosity_pa_s(), v.viscosity_pa_s(),
                                         "effects.viscous_bridge.viscosity_pa_s", "Pa s");
  check_range(visc.viscosity_pa_s, 0.0, kMaxViscosityPaS, "effects.viscous_bridge.viscosity_pa_s",
              true);
  const double h_min = v.has_min_gap_over_d() ? v.min_gap_over_d() : 1e-3;
  check_range(h_min, 1e-6, 0.1, "effects.viscous_bridge.min_gap_over_d");
  visc.min_gap_m = h_min * d;
  return visc;
}

dem::RollingParams plan_rolling_resistance(const v1::RollingResistance& r) {
  dem::RollingParams roll;
  roll.coefficient =
      require(r.has_coefficient(), r.coefficient(), "effects.rolling_resistance.coefficient", "-");
  check_range(roll.coefficient, 0.0, 1.0, "effects.rolling_resistance.coefficient");
  return roll;
}

void plan_effects(const v1::Effects& fx, RunPlan& plan) {
  const double d = plan.engine.grains.diameter_m;
  if (fx.has_gravity())
    throw InputError("effects.gravity",
                     "a homogeneous periodic shear cell cannot carry gravity "
                     "(it is for scenes with walls)");
  // Each effect's scene block is the field of Effects named as the effect.
  dem::check_requirements([&fx](std::string_view name) {
    const auto* field = fx.GetDescriptor()->FindFieldByName(std::string(name));
    return field != nullptr && fx.GetReflection()->HasField(fx, field);
  });
  if (fx.has_capillary()) plan_capillary(fx.capillary(), d, plan);
  if (fx.has_viscous_bridge())
    plan.engine.effects.get<dem::ViscousBridge>() = plan_viscous_bridge(fx.viscous_bridge(), d);
  if (fx.has_rolling_resistance())
    plan.engine.effects.get<dem::RollingResistance>() =
        plan_rolling_resistance(fx.rolling_resistance());
}

// The imposed normal stress: given, from P*, or (constant volume) only a scale.
double planned_normal_stress(const v1::Shear& s, const RunPlan& plan) {
  const double d = plan.engine.grains.diameter_m;
  const bool wet = plan.capillary_force_n.has_value();
  if (s.has_reduced_pressure()) {
    check_positive(s.reduced_pressure(), "shear.reduced_pressure");
    return formulas::normal_stress_from_reduced_pressure(s.reduced_pressure(), d,
                                                         *plan.capillary_force_n);
  }
  if (s.has_normal_stress_pa()) {
    check_positive(s.normal_stress_pa(), "shear.normal_stress_pa");
    return s.normal_stress_pa();
  }
  if (plan.constant_volume) {
    // Only a scale for the time step and preparation: Bagnold's estimate at I = 0.1.
    const double rate = s.shear_rate_per_s();
    return plan.engine.grains.density_kg_m3 * std::pow(rate * d / 0.1, 2);
  }
  throw InputError("shear.normal_stress_pa",
                   wet ? "give normal_stress_pa or reduced_pressure"
                       : "is required for a dry scene (the imposed normal stress, Pa)");
}

// The scene field the imposed normal stress comes from.
const char* normal_stress_field(const v1::Shear& s) {
  if (s.has_reduced_pressure()) return "shear.reduced_pressure";
  if (s.has_normal_stress_pa()) return "shear.normal_stress_pa";
  return "shear.shear_rate_per_s";  // constant volume: Bagnold's scale from the rate
}

// The state: (I or shear rate) x (sigma_n or P*), or shear rate + solid fraction; all four
// numbers of the state are then known (physics.md section 1).
void plan_state(const v1::Shear& s, RunPlan& plan) {
  const double d = plan.engine.grains.diameter_m;
  const double rho = plan.engine.grains.density_kg_m3;
  const bool wet = plan.capillary_force_n.has_value();
  if (s.has_inertial_number() && s.has_shear_rate_per_s())
    throw InputError("shear.inertial_number",
                     "give either inertial_number or shear_rate_per_s, not both");
  if (!s.has_inertial_number() && !s.has_shear_rate_per_s())
    throw InputError("shear.inertial_number", "give inertial_number or shear_rate_per_s");
  if (s.has_normal_stress_pa() && s.has_reduced_pressure())
    throw InputError("shear.reduced_pressure",
                     "give either reduced_pressure or normal_stress_pa, not both");
  if (s.has_reduced_pressure() && !wet)
    throw InputError("shear.reduced_pressure",
                     "needs the capillary effect (P* compares confinement with capillary forces); "
                     "a dry scene gives normal_stress_pa");
  plan.constant_volume = s.has_solid_fraction();
  if (plan.constant_volume) {
    if (!s.has_shear_rate_per_s())
      throw InputError("shear.solid_fraction", "constant volume runs give shear_rate_per_s");
    check_range(s.solid_fraction(), 0.3, 0.74, "shear.solid_fraction");
  }
  plan.normal_stress_pa = planned_normal_stress(s, plan);
  if (plan.normal_stress_pa < 1e-6)
    throw InputError("shear.normal_stress_pa", "the normal stress is too small (< 1 uPa)");
  if (!(plan.normal_stress_pa <= kMaxNormalStressPa))
    throw InputError(normal_stress_field(s), "the normal stress of " +
                                                 number(plan.normal_stress_pa) +
                                                 " Pa is above 1e10 Pa (no grain bears it)");
  plan.inertial_time_s = d / std::sqrt(plan.normal_stress_pa / rho);
  if (s.has_inertial_number()) {
    check_range(s.inertial_number(), 1e-6, 1.0, "shear.inertial_number");
    plan.inertial_number = s.inertial_number();
    plan.shear_rate_per_s = formulas::shear_rate_from_inertial_number(plan.inertial_number, d,
                                                                      plan.normal_stress_pa, rho);
  } else {
    check_positive(s.shear_rate_per_s(), "shear.shear_rate_per_s");
    plan.shear_rate_per_s = s.shear_rate_per_s();
    plan.inertial_number =
        formulas::inertial_number(plan.shear_rate_per_s, d, plan.normal_stress_pa, rho);
    if (plan.inertial_number > 1.0 || plan.inertial_number < 1e-6)
      throw InputError(
          "shear.shear_rate_per_s",
          "gives an inertial number of " + number(plan.inertial_number) + ", outside [1e-6, 1]");
  }
  if (wet)
    plan.reduced_pressure =
        formulas::reduced_pressure(plan.normal_stress_pa, d, *plan.capillary_force_n);
  dem::ShearParams& shear = plan.engine.shear;
  shear.mode = plan.constant_volume ? dem::CellMode::kVolume : dem::CellMode::kPressure;
  shear.shear_rate_per_s = plan.shear_rate_per_s;
  shear.normal_stress_pa = plan.normal_stress_pa;
  shear.solid_fraction = plan.constant_volume ? s.solid_fraction() : 0.0;
}

// kappa, or the Young modulus that a given stiffness level asks for at the imposed stress.
void plan_stiffness(const v1::Material& mat, RunPlan& plan) {
  dem::ContactParams& contact = plan.engine.contact;
  if (mat.has_stiffness_level()) {
    check_range(mat.stiffness_level(), kMinStiffnessLevel, kMaxStiffnessLevel,
                "material.stiffness_level");
    contact.young_modulus_pa = formulas::young_modulus_from_stiffness_level(
        mat.stiffness_level(), contact.poisson_ratio, plan.normal_stress_pa);
  }
  plan.kappa = formulas::stiffness_level(contact.young_modulus_pa, contact.poisson_ratio,
                                         plan.normal_stress_pa);
  if (!mat.has_stiffness_level() &&
      !(plan.kappa >= kMinStiffnessLevel && plan.kappa <= kMaxStiffnessLevel))
    throw InputError("material.young_modulus_pa",
                     "gives a stiffness level kappa = " + number(plan.kappa) + " at " +
                         number(plan.normal_stress_pa) + " Pa, outside [" +
                         number(kMinStiffnessLevel) + ", " + number(kMaxStiffnessLevel) +
                         "]; material.stiffness_level chooses kappa instead");
}

// dt = f sqrt(m_min / k_ref), k_ref the Hertz stiffness carrying F_ref.
void plan_timestep(const v1::Run& run, RunPlan& plan) {
  const dem::EngineParams& e = plan.engine;
  const double d = e.grains.diameter_m;
  const double d_min = d * (1.0 - std::sqrt(3.0) * e.grains.polydispersity);
  const double m_min = e.grains.density_kg_m3 * kPi * d_min * d_min * d_min / 6.0;
  const double f_ref = plan.normal_stress_pa * d * d + plan.capillary_force_n.value_or(0.0);
  const double e_star = e.contact.effective_modulus();
  const double r_star = d / 4.0;
  const double delta_ref = std::pow(f_ref / (4.0 / 3.0 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
  plan.reference_stiffness_n_m = 2.0 * e_star * std::sqrt(r_star * delta_ref);
  const double time_unit = std::sqrt(m_min / plan.reference_stiffness_n_m);
  if (run.has_timestep_fraction() && run.has_timestep_s())
    throw InputError("run.timestep_s", "give either timestep_s or timestep_fraction, not both");
  if (run.has_timestep_s()) {
    check_positive(run.timestep_s(), "run.timestep_s");
    plan.timestep_s = run.timestep_s();
    plan.timestep_fraction = plan.timestep_s / time_unit;
    if (plan.timestep_fraction > kMaxTimestepFraction)
      throw InputError("run.timestep_s",
                       "is above the stability bound: the largest allowed step "
                       "for this scene is " +
                           number(kMaxTimestepFraction * time_unit) + " s");
  } else {
    plan.timestep_fraction = run.has_timestep_fraction() ? run.timestep_fraction() : 0.05;
    if (!(plan.timestep_fraction > 0) || !std::isfinite(plan.timestep_fraction))
      throw InputError("run.timestep_fraction", "must be > 0");
    if (plan.timestep_fraction > kMaxTimestepFraction)
      throw InputError("run.timestep_fraction",
                       "is above the stability bound: the largest allowed value is " +
                           number(kMaxTimestepFraction) + " (got " +
                           number(plan.timestep_fraction) + ")");
    plan.timestep_s = plan.timestep_fraction * time_unit;
  }
  plan.engine.integration.timestep_s = plan.timestep_s;
}

// How far to shear, how often to sample and checkpoint, the neighbour skin and the seed.
void plan_run_length(const v1::Run& run, int threads, RunPlan& plan) {
  dem::IntegrationParams& integration = plan.engine.integration;
  const double skin = run.has_skin_over_d() ? run.skin_over_d() : 0.1;
  check_range(skin, 0.01, 1.0, "run.skin_over_d");
  integration.skin_m = skin * plan.engine.grains.diameter_m;
  integration.threads = threads;

  plan.strain = require(run.has_strain(), run.strain(), "run.strain", "total shear strain");
  check_range(plan.strain, 0.0, 1e4, "run.strain", true);
  plan.sample_every_strain =
      run.has_sample_every_strain() ? run.sample_every_strain() : std::min(0.01, plan.strain / 10);
  check_range(plan.sample_every_strain, 1e-9, plan.strain, "run.sample_every_strain", true);
  plan.checkpoint_every_strain =
      run.has_checkpoint_every_strain() ? run.checkpoint_every_strain() : 0.0;
  check_range(plan.checkpoint_every_strain, 0.0, 1e4, "run.checkpoint_every_strain");
  plan.seed = run.has_seed() ? run.seed() : 1;
}

void plan_preparation(const v1::Preparation& prep, RunPlan& plan) {
  dem::PreparationParams& out = plan.engine.preparation;
  out.initial_solid_fraction =
      prep.has_initial_solid_fraction() ? prep.initial_solid_fraction() : 0.3;
  check_range(out.initial_solid_fraction, 0.05, 0.85, "preparation.initial_solid_fraction");
  const double max_prep = prep.has_max_time_over_inertial() ? prep.max_time_over_inertial() : 400;
  check_range(max_prep, 1.0, 1e5, "preparation.max_time_over_inertial");
  plan.preparation_max_time_s = max_prep * plan.inertial_time_s;
  out.max_time_s = plan.preparation_max_time_s;
  out.seed = plan.seed;
}

}  // namespace

RunPlan plan_run(const v1::Scene& scene, int threads) {
  RunPlan plan;
  plan.name = scene.name();
  if (!scene.has_grains()) throw InputError("grains", "is required");
  if (!scene.has_material()) throw InputError("material", "is required");
  if (!scene.has_shear()) throw InputError("shear", "is required");
  if (!scene.has_run()) throw InputError("run", "is required");
  if (scene.has_accuracy())
    throw InputError("accuracy",
                     "accuracy-targeted scenes are not supported yet; give "
                     "grains.count, run.strain and run.timestep_fraction instead");
  plan_grains(scene.grains(), plan.engine.grains);
  plan_material(scene.material(), plan.engine.contact);
  plan_effects(scene.effects(), plan);
  plan_state(scene.shear(), plan);
  plan_stiffness(scene.material(), plan);
  plan_timestep(scene.run(), plan);
  plan_run_length(scene.run(), threads, plan);
  plan_preparation(scene.preparation(), plan);
  plan.morphology = scene.output().morphology();
  if (plan.morphology && !scene.effects().has_capillary())
    throw InputError("output.morphology",
                     "needs effects.capillary: a dry scene has no liquid to analyse");
  return plan;
}

}  // namespace meniscus::scene
