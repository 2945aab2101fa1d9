#include "meniscus/accuracy/choose.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"

namespace meniscus::accuracy {

namespace {

// The grid the chooser searches. kappa beyond the grains' real stiffness is never proposed; the
// real stiffness itself (no stiffness_level) always is.
constexpr std::uint32_t kParticles[] = {250, 500, 1000, 2000, 4000, 8000, 16000, 32000};
constexpr double kStrains[] = {2, 3, 5, 10, 20, 40, 80};
constexpr double kFractions[] = {0.2, 0.1, 0.05, 0.02};
constexpr double kStiffness[] = {1e3, 3e3, 1e4, 3e4, 1e5, 3e5};

std::string text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

struct Candidate {
  v1::Configuration configuration;
  Prediction prediction;
};

// Worst ratio of predicted error to target (<= 1 meets it).
double shortfall(const Prediction& p, const v1::Accuracy& target, double margin) {
  double worst = 0;
  if (target.has_mu_eff_abs())
    worst = std::max(worst, p.mu_eff_err / (margin * target.mu_eff_abs()));
  if (target.has_solid_fraction_abs())
    worst = std::max(worst, p.solid_fraction_err / (margin * target.solid_fraction_abs()));
  return worst;
}

void check_target(const v1::Accuracy& a) {
  if (!a.has_mu_eff_abs() && !a.has_solid_fraction_abs())
    throw InputError("accuracy", "give mu_eff_abs and/or solid_fraction_abs");
  if (a.has_mu_eff_abs() && !(a.mu_eff_abs() > 0 && std::isfinite(a.mu_eff_abs())))
    throw InputError("accuracy.mu_eff_abs", "must be > 0 (got " + text(a.mu_eff_abs()) + ")");
  if (a.has_solid_fraction_abs() &&
      !(a.solid_fraction_abs() > 0 && std::isfinite(a.solid_fraction_abs())))
    throw InputError("accuracy.solid_fraction_abs",
                     "must be > 0 (got " + text(a.solid_fraction_abs()) + ")");
}

// A scene with every knob set to some value, for planning the grid (the accuracy block removed).
v1::Scene concrete_base(const v1::Scene& scene) {
  v1::Scene base = scene;
  base.clear_accuracy();
  if (!base.grains().has_count()) base.mutable_grains()->set_count(kParticles[0]);
  if (!base.run().has_strain()) base.mutable_run()->set_strain(kStrains[0]);
  return base;
}

}  // namespace

v1::Scene with_configuration(const v1::Scene& scene, const v1::Configuration& c) {
  v1::Scene out = scene;
  out.clear_accuracy();
  out.mutable_grains()->set_count(c.particles());
  out.mutable_run()->set_strain(c.strain());
  if (!out.run().has_timestep_s()) out.mutable_run()->set_timestep_fraction(c.timestep_fraction());
  if (c.has_stiffness_level()) {
    out.mutable_material()->set_stiffness_level(c.stiffness_level());
  } else {
    out.mutable_material()->clear_stiffness_level();
  }
  return out;
}

Resolved resolve_accuracy(const v1::Scene& scene, const v1::CostAndErrorModel& model) {
  const v1::Accuracy& target = scene.accuracy();
  check_target(target);
  const v1::Scene base = concrete_base(scene);
  // The real stiffness: plan the scene without stiffness_level (validates the rest as well).
  v1::Scene real = base;
  real.mutable_material()->clear_stiffness_level();
  const scene::RunPlan real_plan = scene::plan_run(real, 1);
  const double real_kappa = real_plan.kappa;
  // The candidates are planned with the damping ratio the restitution converts to (the same
  // double): the conversion integrates a collision, and once per candidate it made a quote cost
  // most of a second. The chosen scene keeps the restitution the user gave.
  v1::Scene planned = base;
  if (base.material().has_restitution()) {
    planned.mutable_material()->clear_restitution();
    planned.mutable_material()->set_damping_ratio(real_plan.engine.contact.damping_ratio);
  }

  std::vector<std::uint32_t> counts;
  std::vector<double> strains, fractions;
  std::vector<std::optional<double>> levels;
  if (scene.grains().has_count())
    counts = {scene.grains().count()};
  else
    counts.assign(std::begin(kParticles), std::end(kParticles));
  if (scene.run().has_strain())
    strains = {scene.run().strain()};
  else
    strains.assign(std::begin(kStrains), std::end(kStrains));
  if (scene.run().has_timestep_fraction() || scene.run().has_timestep_s())
    fractions = {scene.run().timestep_fraction()};  // unused with timestep_s
  else
    fractions.assign(std::begin(kFractions), std::end(kFractions));
  if (scene.material().has_stiffness_level()) {
    levels = {scene.material().stiffness_level()};
  } else {
    for (double k : kStiffness)
      if (k < real_kappa) levels.emplace_back(k);
    levels.emplace_back(std::nullopt);
  }

  std::optional<Candidate> best, closest;
  double closest_shortfall = std::numeric_limits<double>::infinity();
  std::size_t considered = 0;
  for (const auto level : levels) {
    for (const double f : fractions) {
      v1::Configuration c;
      c.set_particles(counts.front());
      c.set_strain(strains.front());
      c.set_timestep_fraction(f);
      if (level) c.set_stiffness_level(*level);
      std::optional<scene::RunPlan> plan;
      try {
        plan = scene::plan_run(with_configuration(planned, c), 1);
      } catch (const InputError&) {
        continue;  // e.g. this fraction with the scene's other settings is out of range
      }
      for (const std::uint32_t n : counts) {
        for (const double strain : strains) {
          c.set_particles(n);
          c.set_strain(strain);
          const Prediction p = predict_plan(*plan, n, strain, model);
          ++considered;
          const double s = shortfall(p, target, model.margin() > 0 ? model.margin() : 1.0);
          if (s <= 1) {
            if (!best || p.cpu_s < best->prediction.cpu_s) best = Candidate{c, p};
          } else if (s < closest_shortfall) {
            closest_shortfall = s;
            closest = Candidate{c, p};
          }
        }
      }
    }
  }
  if (!best) {
    std::ostringstream why;
    why << "no configuration in range is predicted to meet the target";
    if (closest) {
      why << "; the closest, N = " << closest->configuration.particles() << ", strain "
          << closest->configuration.strain() << ", f " << closest->configuration.timestep_fraction()
          << ", predicts mu_eff +- " << text(closest->prediction.mu_eff_err) << ", phi +- "
          << text(closest->prediction.solid_fraction_err) << " for "
          << text(closest->prediction.cpu_s) << " CPU s";
    }
    throw InputError(
        target.has_mu_eff_abs() ? "accuracy.mu_eff_abs" : "accuracy.solid_fraction_abs", why.str());
  }
  Resolved out;
  out.scene = with_configuration(base, best->configuration);
  v1::Quote& q = out.quote;
  q.set_particles(best->configuration.particles());
  q.set_strain(best->configuration.strain());
  q.set_timestep_fraction(scene::plan_run(out.scene, 1).timestep_fraction);
  if (best->configuration.has_stiffness_level())
    q.set_stiffness_level(best->configuration.stiffness_level());
  q.set_kappa(best->prediction.kappa);
  q.set_predicted_cpu_s(best->prediction.cpu_s);
  q.set_predicted_mu_eff_err(best->prediction.mu_eff_err);
  q.set_predicted_solid_fraction_err(best->prediction.solid_fraction_err);
  if (target.has_mu_eff_abs()) q.set_target_mu_eff_abs(target.mu_eff_abs());
  if (target.has_solid_fraction_abs()) q.set_target_solid_fraction_abs(target.solid_fraction_abs());
  q.set_feasible(true);
  q.set_steps(best->prediction.shear_steps);
  q.set_candidates(static_cast<double>(considered));
  return out;
}

v1::Quote quote_scene(const v1::Scene& scene, const v1::CostAndErrorModel& model) {
  if (scene.has_accuracy()) return resolve_accuracy(scene, model).quote;
  const scene::RunPlan plan = scene::plan_run(scene, 1);
  const Prediction p = predict(scene, model);
  v1::Quote q;
  q.set_particles(plan.engine.grains.count);
  q.set_strain(plan.strain);
  q.set_timestep_fraction(plan.timestep_fraction);
  if (scene.material().has_stiffness_level())
    q.set_stiffness_level(scene.material().stiffness_level());
  q.set_kappa(p.kappa);
  q.set_predicted_cpu_s(p.cpu_s);
  q.set_predicted_mu_eff_err(p.mu_eff_err);
  q.set_predicted_solid_fraction_err(p.solid_fraction_err);
  q.set_feasible(true);
  q.set_steps(p.shear_steps);
  q.set_candidates(1);
  return q;
}

}  // namespace meniscus::accuracy
