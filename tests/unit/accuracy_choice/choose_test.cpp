// The cost and error model and the choice of a configuration for an accuracy target: the
// choice is monotone in the target, respects the knobs a scene fixes, refuses what it cannot
// meet, and its predictions follow the model's formulas (accuracy.proto).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus::accuracy {
namespace {

v1::Scene example(const std::string& name) {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/" + name);
}

v1::Scene with_target(double mu_eff_abs) {
  v1::Scene s = example("dry-accuracy.json");
  s.mutable_accuracy()->set_mu_eff_abs(mu_eff_abs);
  return s;
}

TEST(AccuracyChoice, ATighterTargetNeverGetsACheaperConfiguration) {
  const auto model = default_model();
  double previous_cost = 0;
  for (double target = 0.05; target > 0.0015; target *= 0.8) {
    SCOPED_TRACE(target);
    const Resolved r = resolve_accuracy(with_target(target), model);
    EXPECT_GE(r.quote.predicted_cpu_s(), previous_cost);
    EXPECT_LE(r.quote.predicted_mu_eff_err(), model.margin() * target * (1 + 1e-12));
    previous_cost = r.quote.predicted_cpu_s();
  }
}

TEST(AccuracyChoice, BothTargetsAreMetTogether) {
  v1::Scene s = with_target(0.01);
  s.mutable_accuracy()->set_solid_fraction_abs(0.0005);
  const auto model = default_model();
  const Resolved r = resolve_accuracy(s, model);
  EXPECT_LE(r.quote.predicted_mu_eff_err(), model.margin() * 0.01);
  EXPECT_LE(r.quote.predicted_solid_fraction_err(), model.margin() * 0.0005);
  // The phi target is the tighter one here: the choice costs more than for mu_eff alone.
  EXPECT_GT(r.quote.predicted_cpu_s(),
            resolve_accuracy(with_target(0.01), model).quote.predicted_cpu_s());
}

TEST(AccuracyChoice, KnobsTheSceneGivesStayFixed) {
  v1::Scene s = with_target(0.005);
  s.mutable_grains()->set_count(2000);
  s.mutable_run()->set_timestep_fraction(0.05);
  const Resolved r = resolve_accuracy(s, default_model());
  EXPECT_EQ(r.quote.particles(), 2000u);
  EXPECT_DOUBLE_EQ(r.quote.timestep_fraction(), 0.05);
  EXPECT_EQ(r.scene.grains().count(), 2000u);
  EXPECT_FALSE(r.scene.has_accuracy());
  // The resolved scene is a plain scene the planner accepts, with the quoted knobs.
  const scene::RunPlan plan = scene::plan_run(r.scene, 1);
  EXPECT_DOUBLE_EQ(plan.strain, r.quote.strain());
  EXPECT_NEAR(plan.kappa, r.quote.kappa(), 1e-9 * plan.kappa);
}

TEST(AccuracyChoice, AnImpossibleTargetIsRefusedWithTheClosestConfiguration) {
  try {
    resolve_accuracy(with_target(1e-6), default_model());
    FAIL() << "a target of 1e-6 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "accuracy.mu_eff_abs");
    EXPECT_NE(std::string(e.what()).find("closest"), std::string::npos) << e.what();
  }
}

TEST(AccuracyChoice, ANonPositiveOrMissingTargetIsRefusedByName) {
  v1::Scene s = with_target(-0.01);
  EXPECT_THROW(resolve_accuracy(s, default_model()), InputError);
  s.mutable_accuracy()->clear_mu_eff_abs();
  try {
    resolve_accuracy(s, default_model());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "accuracy");
  }
}

// The prediction of a concrete scene against the formulas of accuracy.proto, term by term.
TEST(AccuracyModel, PredictionFollowsTheDocumentedFormulas) {
  const v1::Scene s = example("dry-quick.json");
  const scene::RunPlan plan = scene::plan_run(s, 1);
  v1::CostAndErrorModel m = default_model();
  const Prediction p = predict(s, m);
  const double n = 500, strain = 3, f = 0.05, kappa = plan.kappa;
  const double shear_steps = std::ceil(strain / (plan.shear_rate_per_s * plan.timestep_s));
  const double prep_steps =
      std::ceil(m.preparation_inertial_times() * plan.inertial_time_s / plan.timestep_s);
  EXPECT_DOUBLE_EQ(p.shear_steps, shear_steps);
  EXPECT_NEAR(p.cpu_s, m.cpu_s_per_particle_step() * n * (shear_steps + prep_steps), 1e-12);
  const double window = strain - m.transient_strain();
  const auto& t = m.solid_fraction();
  const double expected_phi = std::sqrt(
      std::pow(t.statistics() / std::sqrt(n * window), 2) + std::pow(t.finite_size() / n, 2) +
      std::pow(t.timestep() * f * f, 2) + std::pow(t.stiffness() / kappa, 2));
  EXPECT_NEAR(p.solid_fraction_err, expected_phi, 1e-15);
  // Steps per strain grow like sqrt(kappa) / (I f) (physics.md section 5).
  v1::Scene stiffer = s;
  stiffer.mutable_material()->set_stiffness_level(4e4);
  EXPECT_NEAR(predict(stiffer, m).shear_steps / p.shear_steps, 2.0, 1e-3);
}

TEST(AccuracyModel, EffectsMultiplyTheCost) {
  v1::CostAndErrorModel m = default_model();
  const v1::Scene dry = example("dry-quick.json");
  v1::Scene rolling = dry;
  rolling.mutable_effects()->mutable_rolling_resistance()->set_coefficient(0.1);
  EXPECT_NEAR(predict(rolling, m).cpu_s / predict(dry, m).cpu_s, m.rolling_resistance_cost_factor(),
              1e-12);
}

TEST(AccuracyModel, JsonRoundTripAndBadFilesNamed) {
  const v1::CostAndErrorModel m = default_model();
  const v1::CostAndErrorModel back = model_from_json(model_to_json(m), "test");
  EXPECT_EQ(back.SerializeAsString(), m.SerializeAsString());
  try {
    model_from_json(R"({"cpu_s_per_particle_stepz": 1})", "model.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_model("/nonexistent/model.json"), InputError);
}

// The daemon refuses what these refuse; each problem names the file and the field.
TEST(AccuracyModel, UnusableCoefficientsAreRefusedByName) {
  EXPECT_FALSE(check_model(default_model()).has_value());
  const auto refused = [](v1::CostAndErrorModel m) {
    try {
      model_from_json(model_to_json(m), "study-out/model.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  v1::CostAndErrorModel m = default_model();
  m.set_margin(0);
  EXPECT_EQ(refused(m), "study-out/model.json: margin must be in (0, 1] (it is 0)");
  m = default_model();
  m.set_capillary_cost_factor(0);  // a missing cost factor would make bridges free
  EXPECT_EQ(refused(m), "study-out/model.json: capillary_cost_factor must be > 0 (it is 0)");
  m = default_model();
  m.mutable_solid_fraction()->set_finite_size(-1.4);
  EXPECT_EQ(refused(m),
            "study-out/model.json: solid_fraction.finite_size must be >= 0 (it is -1.4)");
  m = default_model();
  m.mutable_mu_eff()->set_statistics(std::nan(""));
  EXPECT_NE(refused(m).find("mu_eff.statistics must be >= 0"), std::string::npos) << refused(m);
  m = default_model();
  m.set_max_strain_extension(0.5);
  EXPECT_EQ(check_model(m)->field, "max_strain_extension");
  m = default_model();
  m.clear_mu_eff();  // absent terms are zeros: no error from that term, allowed
  EXPECT_FALSE(check_model(m).has_value());
}

TEST(AccuracyModel, TheStudiesFitsAreUsable) {
  for (const char* state : {"dry", "wet"})
    for (const char* knob : {"particles", "strain", "timestep", "stiffness"}) {
      const std::string path = std::string(MENISCUS_EXAMPLES_DIR) + "/../docs/accuracy/" + state +
                               "/" + knob + "/model.json";
      EXPECT_NO_THROW(load_model(path)) << path;
    }
}

TEST(AccuracyModel, QuoteOfAPlainSceneIsItsPrediction) {
  const v1::Scene s = example("wet-quick.json");
  const auto m = default_model();
  const v1::Quote q = quote_scene(s, m);
  EXPECT_EQ(q.particles(), 500u);
  EXPECT_DOUBLE_EQ(q.predicted_cpu_s(), predict(s, m).cpu_s);
  EXPECT_FALSE(q.has_target_mu_eff_abs());
}

}  // namespace
}  // namespace meniscus::accuracy
