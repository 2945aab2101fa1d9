// The pure parts of `meniscus study accuracy` (meniscus/accuracy/study.hpp).
#include "meniscus/accuracy/study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "support/input_error.hpp"

namespace meniscus::accuracy {
namespace {

v1::Scene dry_quick() {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/dry-quick.json");
}

using test_support::error_text;

TEST(AccuracyStudyVary, ParsesEachField) {
  const VarySpec n = parse_vary("grains.count=250,500,1000");
  EXPECT_EQ(n.knob, Knob::kParticles);
  ASSERT_EQ(n.values.size(), 3u);
  EXPECT_EQ(*n.values[2], 1000);
  EXPECT_EQ(parse_vary("run.strain=1.5, 3").values[0], 1.5);
  EXPECT_EQ(parse_vary("run.timestep_fraction=0.1,0.02").knob, Knob::kTimestepFraction);
  const VarySpec k = parse_vary("material.stiffness_level=1e3,real,physical,1e4");
  EXPECT_EQ(k.knob, Knob::kStiffnessLevel);
  ASSERT_EQ(k.values.size(), 3u);  // real and physical are the same value
  EXPECT_FALSE(k.values[1].has_value());
  EXPECT_EQ(*k.values[2], 1e4);
}

TEST(AccuracyStudyVary, DropsDuplicateValues) {
  EXPECT_EQ(parse_vary("grains.count=250,250,500").values.size(), 2u);
}

TEST(AccuracyStudyVary, BadSpecsNameTheToken) {
  EXPECT_NE(error_text([] { parse_vary("grains.count"); }).find("FIELD=VALUE"), std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("grains.size=1,2"); }).find("'grains.size'"),
            std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("grains.count=250,abc"); }).find("'abc'"),
            std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("grains.count=250.5"); }).find("'250.5'"),
            std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("run.strain=-1"); }).find("'-1'"), std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("run.strain=2x"); }).find("'2x'"), std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("run.strain=1,,2"); }).find("empty value"),
            std::string::npos);
  EXPECT_NE(error_text([] { parse_vary("run.strain=real"); }).find("'real'"), std::string::npos);
  EXPECT_EQ(error_text([] { parse_vary("run.strain=x"); }).rfind("--vary", 0), 0u);
}

TEST(AccuracyStudyVary, ReferenceSettingTakesOneValue) {
  EXPECT_EQ(parse_setting("grains.count=2000"), (KnobSetting{Knob::kParticles, 2000.0}));
  EXPECT_EQ(parse_setting("material.stiffness_level=real"),
            (KnobSetting{Knob::kStiffnessLevel, std::nullopt}));
  EXPECT_NE(error_text([] { parse_setting("grains.count=1,2"); }).find("one value"),
            std::string::npos);
  EXPECT_EQ(error_text([] { parse_setting("x=1"); }).rfind("--reference", 0), 0u);
}

TEST(AccuracyStudyVary, ValueText) {
  EXPECT_EQ(value_text({Knob::kParticles, 500.0}), "500");
  EXPECT_EQ(value_text({Knob::kStrain, 1.5}), "1.5");
  EXPECT_EQ(value_text({Knob::kStiffnessLevel, std::nullopt}), "real");
}

TEST(AccuracyStudyPlan, OneKnobAtATimeAroundTheBase) {
  const v1::Scene base = dry_quick();  // N 500, strain 3, f 0.05, kappa 1e4
  const StudyPlan plan = plan_study(
      base, {parse_vary("grains.count=250,500,1000"), parse_vary("run.timestep_fraction=0.1")});
  std::vector<std::string> labels;
  for (const auto& c : plan.configurations) labels.push_back(c.label);
  // 500 is the base (deduplicated); the reference (1000 grains, f 0.05) is particles-1000.
  EXPECT_EQ(labels, (std::vector<std::string>{"base", "particles-250", "particles-1000",
                                              "timestep_fraction-0.1"}));
  EXPECT_EQ(plan.configurations[plan.reference].label, "particles-1000");
  EXPECT_EQ(plan.configurations[1].configuration.particles(), 250u);
  EXPECT_EQ(plan.configurations[1].configuration.strain(), 3);
  EXPECT_EQ(plan.configurations[3].scene.run().timestep_fraction(), 0.1);
  EXPECT_EQ(plan.configurations[3].scene.grains().count(), 500u);
  EXPECT_EQ(plan.configurations[3].knob, "timestep_fraction");
  EXPECT_EQ(plan.configurations[3].value, "0.1");
}

TEST(AccuracyStudyPlan, DefaultReferenceCombinesTheMostAccurateValues) {
  const StudyPlan plan =
      plan_study(dry_quick(), {parse_vary("grains.count=250,1000"), parse_vary("run.strain=1.5"),
                               parse_vary("material.stiffness_level=1e3,real")});
  const auto& ref = plan.configurations[plan.reference];
  EXPECT_EQ(ref.label, "reference");  // not among the one-knob configurations: run once more
  EXPECT_EQ(plan.reference, plan.configurations.size() - 1);
  EXPECT_EQ(ref.configuration.particles(), 1000u);
  EXPECT_EQ(ref.configuration.strain(), 3);  // the base's strain is longer than 1.5
  EXPECT_FALSE(ref.configuration.has_stiffness_level());
  EXPECT_NE(plan.reference_explanation.find("material.stiffness_level=real"), std::string::npos);
}

TEST(AccuracyStudyPlan, SmallestTimestepFractionIsTheReference) {
  const StudyPlan plan = plan_study(dry_quick(), {parse_vary("run.timestep_fraction=0.1,0.02")});
  EXPECT_EQ(plan.configurations[plan.reference].label, "timestep_fraction-0.02");
}

TEST(AccuracyStudyPlan, ExplicitReferenceIsAddedOnce) {
  const StudyPlan plan = plan_study(dry_quick(), {parse_vary("grains.count=250")},
                                    {parse_setting("grains.count=2000")});
  ASSERT_EQ(plan.configurations.size(), 3u);
  EXPECT_EQ(plan.configurations[plan.reference].configuration.particles(), 2000u);
  const StudyPlan on_base = plan_study(dry_quick(), {parse_vary("grains.count=250")},
                                       {parse_setting("grains.count=500")});
  EXPECT_EQ(on_base.configurations.size(), 2u);
  EXPECT_EQ(on_base.reference, 0u);
}

TEST(AccuracyStudyPlan, NothingVariedRunsTheBaseAlone) {
  const StudyPlan plan = plan_study(dry_quick(), {});
  EXPECT_EQ(plan.configurations.size(), 1u);
  EXPECT_EQ(plan.reference, 0u);
}

TEST(AccuracyStudyPlan, BadInputsAreRefused) {
  EXPECT_NE(
      error_text([] {
        plan_study(dry_quick(), {parse_vary("grains.count=250"), parse_vary("grains.count=1000")});
      }).find("varied twice"),
      std::string::npos);
  // The scene planner's range check names the field before anything runs.
  EXPECT_NE(error_text([] {
              plan_study(dry_quick(), {parse_vary("grains.count=10")});
            }).find("grains.count"),
            std::string::npos);
}

v1::Summary measured(double mu, double mu_err, double phi, double phi_err) {
  v1::Summary s;
  s.set_status("ok");
  s.set_mu_eff(mu);
  s.set_mu_eff_err(mu_err);
  s.set_solid_fraction(phi);
  s.set_solid_fraction_err(phi_err);
  return s;
}

TEST(AccuracyStudyErrors, DifferenceAndQuadrature) {
  const v1::Summary ref = measured(0.40, 0.004, 0.60, 0.002);
  const ErrorVsReference e = error_vs_reference(measured(0.43, 0.012, 0.59, 0.006), ref, false);
  EXPECT_NEAR(e.mu_eff, 0.03, 1e-12);
  EXPECT_NEAR(e.solid_fraction, 0.01, 1e-12);
  EXPECT_NEAR(e.mu_eff_combined, std::sqrt(0.03 * 0.03 + 0.012 * 0.012 + 0.004 * 0.004), 1e-12);
  EXPECT_NEAR(e.solid_fraction_combined, std::sqrt(0.01 * 0.01 + 0.006 * 0.006 + 0.002 * 0.002),
              1e-12);
  const ErrorVsReference self = error_vs_reference(ref, ref, true);
  EXPECT_EQ(self.mu_eff, 0);
  EXPECT_NEAR(self.mu_eff_combined, 0.004, 1e-15);
}

TEST(AccuracyStudyPareto, HandMadeSet) {
  const std::vector<ParetoPoint> points{
      {1, 0.10},   // cheapest: on the front
      {2, 0.05},   // on
      {3, 0.07},   // dominated by (2, 0.05)
      {4, 0.01},   // on
      {4, 0.02},   // dominated by (4, 0.01): same cost, larger error
      {5, 0.01},   // dominated by (4, 0.01): same error, more cost
      {0.5, NAN},  // failed run: never on the front
  };
  EXPECT_EQ(pareto_front(points),
            (std::vector<bool>{true, true, false, true, false, false, false}));
  EXPECT_EQ(pareto_front({{1, 1}, {1, 1}}), (std::vector<bool>{true, true}));  // ties both stay
}

// Rows made from known coefficients: the fit must give them back.
TEST(AccuracyStudyFit, RecoversKnownCoefficients) {
  const double cpu_per_step = 2.5e-7, mu_stat = 0.8, phi_stat = 0.05;
  const double finite_size_mu = 3.0, finite_size_phi = 0.6, timestep_mu = 2.0;
  auto row = [&](Knob knob, bool varies, double n, double f) {
    FitRow r;
    r.knob = knob;
    r.varies_a_knob = varies;
    r.particles = n;
    r.shear_steps = 20000;
    r.preparation_steps = 5000;
    r.cost_factor = 1.45;
    r.cpu_s = cpu_per_step * r.cost_factor * n * (r.shear_steps + r.preparation_steps);
    r.window = 2;
    r.prior_mu_eff = 0.4;
    r.timestep_fraction = f;
    r.kappa = 1e4;
    r.mu_eff_err = mu_stat * r.prior_mu_eff / std::sqrt(n * r.window);
    r.solid_fraction_err = phi_stat / std::sqrt(n * r.window);
    return r;
  };
  const FitRow reference = row(Knob::kParticles, false, 4000, 0.02);
  std::vector<FitRow> rows{reference, row(Knob::kParticles, true, 250, 0.02),
                           row(Knob::kParticles, true, 500, 0.02),
                           row(Knob::kTimestepFraction, true, 4000, 0.2)};
  // Biases far above the noise (tiny standard errors on the differences).
  for (FitRow& r : rows) {
    double mu_d = 0, phi_d = 0;
    if (r.varies_a_knob && r.knob == Knob::kParticles) {
      mu_d = finite_size_mu * (1 / r.particles - 1 / reference.particles);
      phi_d = finite_size_phi * (1 / r.particles - 1 / reference.particles);
    } else if (r.varies_a_knob) {
      mu_d = timestep_mu * (0.2 * 0.2 - 0.02 * 0.02);
      phi_d = 1e-6;  // buried in the noise: the default stays
    }
    r.error = {mu_d, std::hypot(mu_d, 1e-5), phi_d, std::hypot(phi_d, 1e-4)};
  }
  const v1::CostAndErrorModel fitted = fit_model(rows, reference, "a test");
  const v1::CostAndErrorModel defaults = default_model();
  EXPECT_EQ(fitted.source(), "a test");
  EXPECT_NEAR(fitted.cpu_s_per_particle_step(), cpu_per_step, 1e-15);
  EXPECT_NEAR(fitted.mu_eff().statistics(), mu_stat, 1e-9);
  EXPECT_NEAR(fitted.solid_fraction().statistics(), phi_stat, 1e-9);
  EXPECT_NEAR(fitted.mu_eff().finite_size(), finite_size_mu, 1e-9);
  EXPECT_NEAR(fitted.solid_fraction().finite_size(), finite_size_phi, 1e-9);
  EXPECT_NEAR(fitted.mu_eff().timestep(), timestep_mu, 1e-9);
  EXPECT_EQ(fitted.solid_fraction().timestep(), defaults.solid_fraction().timestep());
  EXPECT_EQ(fitted.mu_eff().stiffness(), defaults.mu_eff().stiffness());  // not varied
  EXPECT_EQ(fitted.margin(), defaults.margin());
}

TEST(AccuracyStudyFit, RowFromARealConfiguration) {
  const StudyPlan plan = plan_study(dry_quick(), {parse_vary("grains.count=250")});
  v1::Summary s = measured(0.4, 0.01, 0.6, 0.003);
  s.set_particles(250);
  s.set_steps(10000);
  s.set_strain(3);
  s.set_cpu_s(2);
  const FitRow r = fit_row(plan.configurations[1], s, {}, default_model());
  EXPECT_TRUE(r.varies_a_knob);
  EXPECT_EQ(r.knob, Knob::kParticles);
  EXPECT_EQ(r.particles, 250);
  EXPECT_GT(r.preparation_steps, 0);
  EXPECT_EQ(r.window, 2);  // strain 3 minus the transient strain 1
  EXPECT_EQ(r.cost_factor, 1);
  EXPECT_NEAR(r.kappa, 1e4, 1);
  EXPECT_FALSE(fit_row(plan.configurations[0], s, {}, default_model()).varies_a_knob);
}

}  // namespace
}  // namespace meniscus::accuracy
