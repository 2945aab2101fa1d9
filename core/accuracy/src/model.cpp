#include "meniscus/accuracy/model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/effects.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/scene/derive.hpp"

namespace meniscus::accuracy {

namespace {

// The model's field for effect Fx's cost factor: <name>_cost_factor (accuracy.proto).
template <class Fx>
const google::protobuf::FieldDescriptor* cost_factor_field() {
  const auto* field =
      v1::CostAndErrorModel::descriptor()->FindFieldByName(std::string(Fx::kName) + "_cost_factor");
  if (field == nullptr)
    throw std::logic_error("accuracy.proto has no " + std::string(Fx::kName) + "_cost_factor");
  return field;
}

}  // namespace

v1::CostAndErrorModel default_model() {
  v1::CostAndErrorModel m;
  m.set_source(
      "Meniscus defaults of 2026-12-13 (docs/accuracy.md): the accuracy study of that day on the "
      "project's 2-core machine (dry and wet polystyrene at I = 0.01, N 500-8000, strain 3-10, "
      "f 0.02-0.2, kappa 1e3 to real) and the quick scenes; dry CPU cost rescaled for the "
      "vectorised dry contact law of that evening; effect cost factors from the effects rows of "
      "2026-12-25 (docs/benchmarks.md)");
  // CPU per particle-step is the dry contact law's (batched and vectorised, contact_batch.hpp):
  // 0.85e-7 s on dry-quick.json. The effects run in the same batches; their factors are the
  // benchmark's cost ratios at N = 4000 (docs/benchmarks.md, native and AVX2 builds): a wet state
  // holds more interacting pairs per grain than a dry one (bridges apart until rupture), so
  // capillary costs 1.3x dry (1.29 native, 1.27 AVX2), the viscous bridge 1.04x more, rolling
  // resistance 1.35x dry (1.31 native, 1.37 AVX2). The study's preparations took ~12 t_i.
  m.set_cpu_s_per_particle_step(0.85e-7);
  // Each effect's kCostFactor (its header).
  dem::Effects::for_each([&]<class Fx>() {
    m.GetReflection()->SetDouble(&m, cost_factor_field<Fx>(), Fx::kCostFactor);
  });
  m.set_preparation_inertial_times(12);
  m.set_transient_strain(1.0);
  // mu_eff's statistics term is relative to the prior mu_eff (see prior_mu_eff): 0.42-0.63 in
  // the study's fits. Finite size: dry mu_eff at N = 500 lies 0.009 above N = 4000's (a fit of
  // the differences against 1/N gives 3.7); timestep: no bias resolved between f = 0.02 and 0.2
  // (the coefficient bounds it); stiffness: none resolved for mu_eff between kappa 1e3 and real.
  v1::ErrorTerms* mu = m.mutable_mu_eff();
  mu->set_statistics(0.55);
  mu->set_finite_size(3.5);
  mu->set_timestep(0.25);
  mu->set_stiffness(5);
  // phi: statistics 0.019-0.039; finite size: wet phi at N = 500 is 0.0028 below N = 2000's
  // (1.4 from the fit against 1/N); stiffness: kappa = 1e3 packs 0.0054 denser than real grains.
  v1::ErrorTerms* phi = m.mutable_solid_fraction();
  phi->set_statistics(0.024);
  phi->set_finite_size(1.4);
  phi->set_timestep(0.05);
  phi->set_stiffness(5);
  m.set_margin(0.8);
  m.set_max_strain_extension(3);
  return m;
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A problem when `value` is not finite or not above (strictly: `positive`) zero.
std::optional<ModelProblem> check_coefficient(const std::string& field, double value,
                                              bool positive) {
  if (std::isfinite(value) && (positive ? value > 0 : value >= 0)) return std::nullopt;
  return ModelProblem{field, std::string("must be ") + (positive ? "> 0" : ">= 0") + " (it is " +
                                 number_text(value) + ")"};
}

}  // namespace

std::optional<ModelProblem> check_model(const v1::CostAndErrorModel& model) {
  // A missing cost (0) would make an effect or the whole run free: every cost must be given.
  if (auto problem =
          check_coefficient("cpu_s_per_particle_step", model.cpu_s_per_particle_step(), true))
    return problem;
  std::optional<ModelProblem> effect_problem;
  dem::Effects::for_each([&]<class Fx>() {
    const auto* field = cost_factor_field<Fx>();
    if (!effect_problem)
      effect_problem =
          check_coefficient(field->name(), model.GetReflection()->GetDouble(model, field), true);
  });
  if (effect_problem) return effect_problem;
  const std::pair<const char*, double> lengths[] = {
      {"preparation_inertial_times", model.preparation_inertial_times()},
      {"transient_strain", model.transient_strain()}};
  for (const auto& [field, value] : lengths)
    if (auto problem = check_coefficient(field, value, false)) return problem;
  for (const auto& [name, terms] : {std::pair{"mu_eff", &model.mu_eff()},
                                    std::pair{"solid_fraction", &model.solid_fraction()}}) {
    const std::string prefix = std::string(name) + ".";
    const std::pair<const char*, double> coefficients[] = {{"statistics", terms->statistics()},
                                                           {"finite_size", terms->finite_size()},
                                                           {"timestep", terms->timestep()},
                                                           {"stiffness", terms->stiffness()}};
    for (const auto& [field, value] : coefficients)
      if (auto problem = check_coefficient(prefix + field, value, false)) return problem;
  }
  if (!(model.margin() > 0 && model.margin() <= 1))
    return ModelProblem{"margin", "must be in (0, 1] (it is " + number_text(model.margin()) + ")"};
  if (!(model.max_strain_extension() >= 1 && std::isfinite(model.max_strain_extension())))
    return ModelProblem{"max_strain_extension",
                        "must be >= 1 (it is " + number_text(model.max_strain_extension()) + ")"};
  return std::nullopt;
}

v1::CostAndErrorModel model_from_json(const std::string& json, const std::string& origin) {
  v1::CostAndErrorModel model;
  const auto status = proto::from_json(json, model, proto::UnknownFields::kRejected);
  if (!status.ok()) throw InputError(origin, std::string(status.message()));
  if (const auto problem = check_model(model))
    throw InputError(origin, problem->field + " " + problem->message);
  return model;
}

v1::CostAndErrorModel load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the model file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return model_from_json(bytes.str(), path);
}

std::string model_to_json(const v1::CostAndErrorModel& model) {
  return proto::to_json(model, {.indented = true});
}

std::string quote_to_json(const v1::Quote& quote) {
  std::string json = proto::to_json(quote, {.indented = true});
  // The real stiffness is an explicit null, not a missing key.
  if (!quote.has_stiffness_level()) json.insert(1, "\n \"stiffness_level\": null,");
  return json;
}

double averaging_window(double strain, const v1::CostAndErrorModel& model) {
  return std::max(strain - model.transient_strain(), 0.5 * strain);
}

namespace {

// The dry mu(I) of dense frictional spheres (Jop et al. 2006 form, mu_0 0.26, mu_2 0.6,
// I_0 0.28: close to the engine's dry-quick and collisional hard-case numbers).
double prior_dry(double inertial) {
  if (!(inertial > 0)) return 0.3;
  return 0.26 + (0.6 - 0.26) / (1 + 0.28 / inertial);
}

double quadrature(const v1::ErrorTerms& t, double statistics_scale, double n, double window,
                  double f, double kappa) {
  const double stat = t.statistics() * statistics_scale / std::sqrt(n * window);
  const double size = t.finite_size() / n;
  const double step = t.timestep() * f * f;
  const double soft = t.stiffness() / kappa;
  return std::sqrt(stat * stat + size * size + step * step + soft * soft);
}

double prior_from_plan(const scene::RunPlan& plan) {
  double mu = prior_dry(plan.inertial_number);
  // Cohesion adds ~C*/P* (Mohr-Coulomb, physics.md section 7), softened below P* = 1 as the
  // engine's strong-cohesion hard cases show (mu_eff 2.1 at P* = 0.1, 3.1 at 0.05).
  if (plan.reduced_pressure && *plan.reduced_pressure > 0)
    mu += 0.3 / std::pow(*plan.reduced_pressure, 0.7);
  return mu;
}

}  // namespace

double prior_mu_eff(const v1::Scene& scene) {
  return prior_from_plan(scene::plan_run(scene, 1));
}

double effects_cost_factor(const dem::EffectParams& effects, const v1::CostAndErrorModel& model) {
  double factor = 1;
  dem::Effects::for_each([&]<class Fx>() {
    if (effects.has<Fx>())
      factor *= model.GetReflection()->GetDouble(model, cost_factor_field<Fx>());
  });
  return factor;
}

Prediction predict_plan(const scene::RunPlan& plan, double n, double strain,
                        const v1::CostAndErrorModel& model) {
  Prediction p;
  const double dt = plan.timestep_s;
  p.kappa = plan.kappa;
  p.shear_steps = std::ceil(strain / (plan.shear_rate_per_s * dt));
  p.preparation_steps = std::ceil(model.preparation_inertial_times() * plan.inertial_time_s / dt);
  const double factor = effects_cost_factor(plan.engine.effects, model);
  p.cpu_s = model.cpu_s_per_particle_step() * factor * n * (p.shear_steps + p.preparation_steps);
  const double window = averaging_window(strain, model);
  const double f = plan.timestep_fraction;
  p.mu_eff_err = quadrature(model.mu_eff(), prior_from_plan(plan), n, window, f, plan.kappa);
  p.solid_fraction_err = quadrature(model.solid_fraction(), 1.0, n, window, f, plan.kappa);
  return p;
}

Prediction predict(const v1::Scene& scene, const v1::CostAndErrorModel& model) {
  const scene::RunPlan plan = scene::plan_run(scene, 1);
  return predict_plan(plan, plan.engine.grains.count, plan.strain, model);
}

}  // namespace meniscus::accuracy
