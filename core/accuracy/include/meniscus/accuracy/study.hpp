#pragma once
// Accuracy studies (`meniscus study accuracy`): the configurations to run around a base scene,
// one knob at a time, the reference they are measured against, their errors, the Pareto front of
// error against CPU time and a cost and error model fitted from the measured rows.
// Pure logic: no file I/O, no runner; the caller runs the scenes and hands back their summaries.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/result.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::accuracy {

// The four knobs an accuracy study varies (the same four an accuracy target chooses).
enum class Knob { kParticles, kStrain, kTimestepFraction, kStiffnessLevel };

std::string knob_field(Knob knob);  // the scene field: "grains.count", ...
std::string knob_name(Knob knob);   // a file-name-safe name: "particles", "strain", ...

// One value of one knob. For the stiffness an absent value means the real Young modulus.
struct KnobSetting {
  Knob knob = Knob::kParticles;
  std::optional<double> value;
  bool operator==(const KnobSetting&) const = default;
};

struct VarySpec {
  Knob knob = Knob::kParticles;
  std::vector<std::optional<double>> values;  // in the order given, duplicates removed
};

// "FIELD=v1,v2,..." (FIELD: grains.count, run.strain, run.timestep_fraction,
// material.stiffness_level; stiffness values may be `real` or `physical`). Throws InputError
// with field `flag` naming the bad token.
VarySpec parse_vary(const std::string& spec, const std::string& flag = "--vary");
// "FIELD=value", the same fields and values.
KnobSetting parse_setting(const std::string& spec, const std::string& flag = "--reference");

// "500", "1.5", "0.02", "1e+04", "real".
std::string value_text(const KnobSetting& setting);
// The scene's value of a knob (plan defaults filled in: a missing timestep fraction is 0.05).
KnobSetting setting_of(const v1::Scene& scene, Knob knob);
v1::Scene with_setting(const v1::Scene& scene, const KnobSetting& setting);

// true when `a` is at least as accurate as `b` would be (more grains, more strain, smaller
// timestep fraction, stiffer; the real stiffness beats every level).
bool more_accurate(const KnobSetting& a, const KnobSetting& b);

struct StudyConfiguration {
  std::string label;  // unique, file-name safe: "base", "particles-250", "reference"
  std::string knob;   // knob_name() of the knob this configuration varies, or "base"/"reference"
  std::string value;  // value_text() of that knob, empty for base and reference
  v1::Scene scene;
  v1::Configuration configuration;  // its four knobs
};

struct StudyPlan {
  std::vector<StudyConfiguration> configurations;  // base first, deduplicated
  std::size_t reference = 0;                       // index into configurations
  std::string reference_explanation;               // how the reference was chosen, for the report
};

// The base scene with its knobs written explicitly (accuracy-targeted scenes resolved with the
// shipped model), so that identical runs compare equal.
v1::Scene concrete_scene(const v1::Scene& scene);

// One-knob-at-a-time around the base; the reference is, per varied knob, its most accurate value
// (base value included) unless `reference` sets knobs explicitly; it is added as one more
// configuration when not already in the list. Throws InputError for a knob varied twice.
StudyPlan plan_study(const v1::Scene& base, const std::vector<VarySpec>& vary,
                     const std::vector<KnobSetting>& reference = {});

struct ErrorVsReference {
  double mu_eff = 0;           // |mu - mu_ref|
  double mu_eff_combined = 0;  // sqrt(d^2 + se^2 + se_ref^2); the reference itself: se
  double solid_fraction = 0;   // |phi - phi_ref|
  double solid_fraction_combined = 0;
};

ErrorVsReference error_vs_reference(const v1::Summary& run, const v1::Summary& reference,
                                    bool is_reference);

struct ParetoPoint {
  double cost = 0;
  double error = 0;
};
// true for each point no other point dominates (cost <= and error <=, one of them strictly).
// Points with a non-finite coordinate are never on the front.
std::vector<bool> pareto_front(const std::vector<ParetoPoint>& points);

// What a fit of the model needs from one measured configuration (all derived by fit_row).
struct FitRow {
  Knob knob = Knob::kParticles;
  bool varies_a_knob = false;  // false for the base and the reference
  double particles = 0;
  double shear_steps = 0;
  double preparation_steps = 0;
  double cost_factor = 1;  // the effects' cost multipliers
  double cpu_s = 0;
  double window = 0;  // averaging window, a strain
  double prior_mu_eff = 0;
  double timestep_fraction = 0;
  double kappa = 0;
  double mu_eff_err = 0;
  double solid_fraction_err = 0;
  ErrorVsReference error;  // against the reference
};

FitRow fit_row(const StudyConfiguration& configuration, const v1::Summary& summary,
               const ErrorVsReference& error, const v1::CostAndErrorModel& model);

// default_model() with the coefficients the rows can measure replaced by their medians:
// cpu_s_per_particle_step = cpu_s / (cost_factor N (shear + preparation steps)); statistics =
// standard error * sqrt(N window) (divided by the prior for mu_eff); the bias terms from rows that
// differ from the reference in one knob by more than twice their combined standard error.
v1::CostAndErrorModel fit_model(const std::vector<FitRow>& rows, const FitRow& reference,
                                const std::string& source);

}  // namespace meniscus::accuracy
