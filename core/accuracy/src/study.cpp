#include "meniscus/accuracy/study.hpp"

#include <google/protobuf/util/message_differencer.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"

namespace meniscus::accuracy {

namespace {

constexpr Knob kAllKnobs[] = {Knob::kParticles, Knob::kStrain, Knob::kTimestepFraction,
                              Knob::kStiffnessLevel};

// The scene field and the file-name-safe name of each knob, in the order of Knob.
struct KnobNames {
  const char* field;
  const char* name;
};
constexpr KnobNames kKnobNames[] = {{"grains.count", "particles"},
                                    {"run.strain", "strain"},
                                    {"run.timestep_fraction", "timestep_fraction"},
                                    {"material.stiffness_level", "stiffness_level"}};
static_assert(std::size(kKnobNames) == std::size(kAllKnobs));

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(trim(part));
  if (!text.empty() && text.back() == separator) parts.push_back("");
  return parts;
}

std::string supported_fields() {
  std::string list;
  for (Knob knob : kAllKnobs) list += (list.empty() ? "" : ", ") + knob_field(knob);
  return list;
}

Knob parse_field(const std::string& field, const std::string& flag) {
  for (Knob knob : kAllKnobs)
    if (field == knob_field(knob)) return knob;
  throw InputError(flag,
                   "unknown field '" + field + "' (expected one of " + supported_fields() + ")");
}

// A number with nothing after it; std::stod alone accepts "12abc".
std::optional<double> parse_number(const std::string& token) {
  if (token.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(token, &used);
    if (used != token.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<double> parse_value(Knob knob, const std::string& token, const std::string& flag) {
  const std::string field = knob_field(knob);
  if (knob == Knob::kStiffnessLevel && (token == "real" || token == "physical"))
    return std::nullopt;
  const std::optional<double> v = parse_number(token);
  const std::string expected = knob == Knob::kParticles        ? "a whole number >= 1"
                               : knob == Knob::kStiffnessLevel ? "a number > 0, real or physical"
                                                               : "a number > 0";
  if (!v || !(*v > 0) || (knob == Knob::kParticles && (*v != std::floor(*v) || *v > 4e9)))
    throw InputError(flag, field + ": bad value '" + token + "' (expected " + expected + ")");
  return v;
}

std::pair<Knob, std::string> split_assignment(const std::string& spec, const std::string& flag) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos)
    throw InputError(flag,
                     "'" + spec + "' is not FIELD=VALUE (fields: " + supported_fields() + ")");
  const Knob knob = parse_field(trim(spec.substr(0, eq)), flag);
  return {knob, spec.substr(eq + 1)};
}

bool same_scene(const v1::Scene& a, const v1::Scene& b) {
  return google::protobuf::util::MessageDifferencer::Equals(a, b);
}

v1::Configuration configuration_of(const v1::Scene& scene) {
  v1::Configuration c;
  c.set_particles(scene.grains().count());
  c.set_strain(scene.run().strain());
  c.set_timestep_fraction(setting_of(scene, Knob::kTimestepFraction).value.value_or(0));
  if (scene.material().has_stiffness_level())
    c.set_stiffness_level(scene.material().stiffness_level());
  return c;
}

// Where `scene` is in the list, or the list's size.
std::size_t find_scene(const std::vector<StudyConfiguration>& list, const v1::Scene& scene) {
  for (std::size_t k = 0; k < list.size(); ++k)
    if (same_scene(list[k].scene, scene)) return k;
  return list.size();
}

// Checks the scene first, so that a bad value stops the study before anything runs.
StudyConfiguration make_configuration(std::string label, std::string knob, std::string value,
                                      const v1::Scene& scene) {
  (void)scene::plan_run(scene, 1);
  return {std::move(label), std::move(knob), std::move(value), scene, configuration_of(scene)};
}

// The label of one knob's value: "particles-250", "stiffness_level-real".
std::string setting_label(const KnobSetting& s) {
  return knob_name(s.knob) + "-" + value_text(s);
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

bool usable(double v) {
  return std::isfinite(v) && v > 0;
}

// The median of the usable (finite, positive) estimates, if there is one.
std::optional<double> usable_median(const std::vector<double>& estimates) {
  std::vector<double> good;
  for (double e : estimates)
    if (usable(e)) good.push_back(e);
  if (good.empty()) return std::nullopt;
  return median(good);
}

// The part of a knob's bias that differs between row and reference (the model's 1/N, f^2,
// 1/kappa); 0 for the strain, which has no bias term.
double bias_lever(const FitRow& row, const FitRow& reference) {
  switch (row.knob) {
    case Knob::kParticles:
      return std::abs(1 / row.particles - 1 / reference.particles);
    case Knob::kTimestepFraction:
      return std::abs(row.timestep_fraction * row.timestep_fraction -
                      reference.timestep_fraction * reference.timestep_fraction);
    case Knob::kStiffnessLevel:
      return std::abs(1 / row.kappa - 1 / reference.kappa);
    case Knob::kStrain:
      return 0;
  }
  return 0;
}

// A difference resolved above the noise: more than twice the combined standard errors.
std::optional<double> significant(double difference, double combined) {
  const double noise = std::sqrt(std::max(combined * combined - difference * difference, 0.0));
  if (!(difference > 2 * noise)) return std::nullopt;
  return difference;
}

struct BiasFit {
  std::optional<double> mu_eff;
  std::optional<double> solid_fraction;
};

BiasFit fit_bias(const std::vector<FitRow>& rows, const FitRow& reference, Knob knob) {
  std::vector<double> mu, phi;
  for (const FitRow& row : rows) {
    if (!row.varies_a_knob || row.knob != knob) continue;
    const double lever = bias_lever(row, reference);
    if (!(lever > 0)) continue;
    if (auto d = significant(row.error.mu_eff, row.error.mu_eff_combined)) mu.push_back(*d / lever);
    if (auto d = significant(row.error.solid_fraction, row.error.solid_fraction_combined))
      phi.push_back(*d / lever);
  }
  return {usable_median(mu), usable_median(phi)};
}

// Replaces the terms a fit measured; keeps the others.
void apply_bias(const BiasFit& fit, void (v1::ErrorTerms::*set)(double), v1::ErrorTerms& mu,
                v1::ErrorTerms& phi) {
  if (fit.mu_eff) (mu.*set)(*fit.mu_eff);
  if (fit.solid_fraction) (phi.*set)(*fit.solid_fraction);
}

}  // namespace

std::string knob_field(Knob knob) {
  return kKnobNames[static_cast<std::size_t>(knob)].field;
}

std::string knob_name(Knob knob) {
  return kKnobNames[static_cast<std::size_t>(knob)].name;
}

VarySpec parse_vary(const std::string& spec, const std::string& flag) {
  const auto [knob, list] = split_assignment(spec, flag);
  VarySpec vary{knob, {}};
  for (const std::string& token : split(list, ',')) {
    if (token.empty()) throw InputError(flag, knob_field(knob) + ": empty value in '" + spec + "'");
    const auto value = parse_value(knob, token, flag);
    if (std::find(vary.values.begin(), vary.values.end(), value) == vary.values.end())
      vary.values.push_back(value);
  }
  if (vary.values.empty())
    throw InputError(flag, knob_field(knob) + ": no values in '" + spec + "'");
  return vary;
}

KnobSetting parse_setting(const std::string& spec, const std::string& flag) {
  const auto [knob, token] = split_assignment(spec, flag);
  if (token.find(',') != std::string::npos)
    throw InputError(flag, knob_field(knob) + ": one value expected, got '" + token + "'");
  return {knob, parse_value(knob, trim(token), flag)};
}

std::string value_text(const KnobSetting& setting) {
  if (!setting.value) return "real";
  std::ostringstream s;
  s << *setting.value;  // 6 significant digits: 500, 1.5, 0.02, 10000
  return s.str();
}

KnobSetting setting_of(const v1::Scene& scene, Knob knob) {
  switch (knob) {
    case Knob::kParticles:
      return {knob, static_cast<double>(scene.grains().count())};
    case Knob::kStrain:
      return {knob, scene.run().strain()};
    case Knob::kTimestepFraction:
      return {knob, scene.run().has_timestep_fraction() ? scene.run().timestep_fraction() : 0.05};
    case Knob::kStiffnessLevel:
      if (!scene.material().has_stiffness_level()) return {knob, std::nullopt};
      return {knob, scene.material().stiffness_level()};
  }
  return {knob, std::nullopt};
}

v1::Scene with_setting(const v1::Scene& scene, const KnobSetting& setting) {
  v1::Scene out = scene;
  switch (setting.knob) {
    case Knob::kParticles:
      out.mutable_grains()->set_count(static_cast<std::uint32_t>(setting.value.value_or(0)));
      break;
    case Knob::kStrain:
      out.mutable_run()->set_strain(setting.value.value_or(0));
      break;
    case Knob::kTimestepFraction:
      out.mutable_run()->clear_timestep_s();  // the fraction replaces a given step
      out.mutable_run()->set_timestep_fraction(setting.value.value_or(0));
      break;
    case Knob::kStiffnessLevel:
      if (setting.value)
        out.mutable_material()->set_stiffness_level(*setting.value);
      else
        out.mutable_material()->clear_stiffness_level();
      break;
  }
  return out;
}

bool more_accurate(const KnobSetting& a, const KnobSetting& b) {
  if (a.knob == Knob::kStiffnessLevel) {
    if (!a.value) return true;  // the real stiffness is the most accurate
    if (!b.value) return false;
  }
  if (a.knob == Knob::kTimestepFraction) return *a.value <= *b.value;
  return *a.value >= *b.value;
}

v1::Scene concrete_scene(const v1::Scene& scene) {
  v1::Scene out =
      scene.has_accuracy() ? resolve_accuracy(scene, default_model()).scene : v1::Scene(scene);
  const scene::RunPlan plan = scene::plan_run(out, 1);  // throws InputError for a bad scene
  // A given step stays as given; otherwise the fraction the run will use is written.
  if (!out.run().has_timestep_s()) out.mutable_run()->set_timestep_fraction(plan.timestep_fraction);
  return out;
}

StudyPlan plan_study(const v1::Scene& base_scene, const std::vector<VarySpec>& vary,
                     const std::vector<KnobSetting>& reference) {
  const v1::Scene base = concrete_scene(base_scene);
  StudyPlan plan;
  plan.configurations.push_back(make_configuration("base", "base", "", base));
  std::vector<Knob> seen;
  for (const VarySpec& spec : vary) {
    if (std::find(seen.begin(), seen.end(), spec.knob) != seen.end())
      throw InputError("--vary", knob_field(spec.knob) + " is varied twice (give one list)");
    seen.push_back(spec.knob);
    for (const auto& value : spec.values) {
      const KnobSetting setting{spec.knob, value};
      const v1::Scene scene = with_setting(base, setting);
      if (find_scene(plan.configurations, scene) < plan.configurations.size()) continue;
      plan.configurations.push_back(make_configuration(setting_label(setting), knob_name(spec.knob),
                                                       value_text(setting), scene));
    }
  }

  v1::Scene reference_scene = base;
  std::string explanation;
  if (!reference.empty()) {
    explanation = "given with --reference:";
    for (const KnobSetting& s : reference) {
      reference_scene = with_setting(reference_scene, s);
      explanation += " " + knob_field(s.knob) + "=" + value_text(s);
    }
  } else {
    explanation = "the most accurate value of each varied knob:";
    for (const VarySpec& spec : vary) {
      KnobSetting best = setting_of(base, spec.knob);
      for (const auto& value : spec.values)
        if (!more_accurate(best, {spec.knob, value})) best = {spec.knob, value};
      reference_scene = with_setting(reference_scene, best);
      explanation += " " + knob_field(spec.knob) + "=" + value_text(best);
    }
    if (vary.empty()) explanation = "the base scene (nothing varied)";
  }
  plan.reference = find_scene(plan.configurations, reference_scene);
  if (plan.reference == plan.configurations.size())
    plan.configurations.push_back(
        make_configuration("reference", "reference", "", reference_scene));
  plan.reference_explanation = explanation;
  return plan;
}

ErrorVsReference error_vs_reference(const v1::Summary& run, const v1::Summary& reference,
                                    bool is_reference) {
  ErrorVsReference e;
  e.mu_eff = std::abs(run.mu_eff() - reference.mu_eff());
  e.solid_fraction = std::abs(run.solid_fraction() - reference.solid_fraction());
  // Against itself only its own standard error is left; otherwise both runs' errors add.
  const double mu_ref_err = is_reference ? 0 : reference.mu_eff_err();
  const double phi_ref_err = is_reference ? 0 : reference.solid_fraction_err();
  e.mu_eff_combined = std::hypot(e.mu_eff, run.mu_eff_err(), mu_ref_err);
  e.solid_fraction_combined = std::hypot(e.solid_fraction, run.solid_fraction_err(), phi_ref_err);
  return e;
}

std::vector<bool> pareto_front(const std::vector<ParetoPoint>& points) {
  std::vector<bool> front(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ParetoPoint& p = points[i];
    if (!std::isfinite(p.cost) || !std::isfinite(p.error)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
      const ParetoPoint& q = points[j];
      if (j == i || !std::isfinite(q.cost) || !std::isfinite(q.error)) continue;
      dominated = q.cost <= p.cost && q.error <= p.error && (q.cost < p.cost || q.error < p.error);
    }
    front[i] = !dominated;
  }
  return front;
}

FitRow fit_row(const StudyConfiguration& configuration, const v1::Summary& summary,
               const ErrorVsReference& error, const v1::CostAndErrorModel& model) {
  const scene::RunPlan plan = scene::plan_run(configuration.scene, 1);
  FitRow row;
  for (Knob knob : kAllKnobs)
    if (configuration.knob == knob_name(knob)) row.knob = knob, row.varies_a_knob = true;
  row.particles = summary.particles();
  row.shear_steps = summary.steps();
  // The summary does not count preparation steps: the model's own estimate, as in predict().
  row.preparation_steps =
      predict_plan(plan, summary.particles(), summary.strain(), model).preparation_steps;
  row.cost_factor = effects_cost_factor(plan.engine.effects, model);
  row.cpu_s = summary.cpu_s();
  row.window = averaging_window(summary.strain(), model);
  row.prior_mu_eff = prior_mu_eff(configuration.scene);
  row.timestep_fraction = plan.timestep_fraction;
  row.kappa = plan.kappa;
  row.mu_eff_err = summary.mu_eff_err();
  row.solid_fraction_err = summary.solid_fraction_err();
  row.error = error;
  return row;
}

v1::CostAndErrorModel fit_model(const std::vector<FitRow>& rows, const FitRow& reference,
                                const std::string& source) {
  v1::CostAndErrorModel model = default_model();
  model.set_source(source);
  std::vector<double> cost, mu_stat, phi_stat;
  for (const FitRow& r : rows) {
    cost.push_back(r.cpu_s / (r.cost_factor * r.particles * (r.shear_steps + r.preparation_steps)));
    const double scale = std::sqrt(r.particles * r.window);
    if (r.prior_mu_eff > 0) mu_stat.push_back(r.mu_eff_err * scale / r.prior_mu_eff);
    phi_stat.push_back(r.solid_fraction_err * scale);
  }
  if (auto cpu = usable_median(cost)) model.set_cpu_s_per_particle_step(*cpu);
  v1::ErrorTerms& mu = *model.mutable_mu_eff();
  v1::ErrorTerms& phi = *model.mutable_solid_fraction();
  if (auto stat = usable_median(mu_stat)) mu.set_statistics(*stat);
  if (auto stat = usable_median(phi_stat)) phi.set_statistics(*stat);
  apply_bias(fit_bias(rows, reference, Knob::kParticles), &v1::ErrorTerms::set_finite_size, mu,
             phi);
  apply_bias(fit_bias(rows, reference, Knob::kTimestepFraction), &v1::ErrorTerms::set_timestep, mu,
             phi);
  apply_bias(fit_bias(rows, reference, Knob::kStiffnessLevel), &v1::ErrorTerms::set_stiffness, mu,
             phi);
  return model;
}

}  // namespace meniscus::accuracy
