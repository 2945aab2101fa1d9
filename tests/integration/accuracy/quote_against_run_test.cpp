// Quotes against what the runs cost: the quick scenes' predicted CPU time within a factor 2 of
// the measured one (issue 7), an accuracy-targeted scene run to its target, and a run whose
// model was too optimistic extending its strain rather than reporting a miss silently.
#include <gtest/gtest.h>

#include <iostream>

#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

v1::Scene example(const std::string& name) {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/" + name);
}

runner::RunResult run(const v1::Scene& scene, std::optional<v1::CostAndErrorModel> model = {}) {
  runner::RunOptions options;
  options.threads = 1;  // the model quotes one thread's CPU time
  options.accuracy_model = std::move(model);
  return runner::run_scene(scene, options);
}

class QuickSceneQuote : public ::testing::TestWithParam<const char*> {};

TEST_P(QuickSceneQuote, PredictedCpuTimeIsWithinAFactorTwoOfTheMeasuredOne) {
  const v1::Scene scene = example(GetParam());
  const v1::Quote quote = accuracy::quote_scene(scene, accuracy::default_model());
  const v1::Summary s = run(scene).summary;
  ASSERT_EQ(s.status(), "ok");
  std::cout << GetParam() << ": predicted " << quote.predicted_cpu_s() << " CPU s, measured "
            << s.cpu_s() << " s\n";
  EXPECT_GT(s.cpu_s(), quote.predicted_cpu_s() / 2);
  EXPECT_LT(s.cpu_s(), quote.predicted_cpu_s() * 2);
  EXPECT_NEAR(s.steps(), quote.steps(), 2);  // the runner rounds, the model takes the ceiling
}

INSTANTIATE_TEST_SUITE_P(Quick, QuickSceneQuote,
                         ::testing::Values("dry-quick.json", "wet-quick.json"),
                         [](const auto& param) {
                           std::string name = param.param;
                           return name.substr(0, name.find('-'));
                         });

TEST(AccuracyTargetedRun, MeetsItsTargetAndSaysSo) {
  const v1::Scene scene = example("dry-accuracy.json");  // mu_eff +- 0.01 at I = 0.05
  const v1::Summary s = run(scene).summary;
  ASSERT_EQ(s.status(), "ok");
  ASSERT_TRUE(s.has_target_mu_eff_abs());
  EXPECT_DOUBLE_EQ(s.target_mu_eff_abs(), 0.01);
  EXPECT_TRUE(s.accuracy_met()) << "mu_eff_err " << s.mu_eff_err();
  EXPECT_LE(s.mu_eff_err(), 0.01);
  EXPECT_GT(s.predicted_cpu_s(), 0);
  EXPECT_GT(s.predicted_mu_eff_err(), 0);
  // The configuration the quote promised is the one that ran.
  const v1::Quote quote = accuracy::quote_scene(scene, accuracy::default_model());
  EXPECT_EQ(s.particles(), quote.particles());
  EXPECT_DOUBLE_EQ(s.planned_strain(), quote.strain());
  EXPECT_DOUBLE_EQ(s.predicted_cpu_s(), quote.predicted_cpu_s());
}

TEST(AccuracyTargetedRun, AnOptimisticModelMakesTheRunExtendItsStrain) {
  v1::Scene scene = example("dry-accuracy.json");
  scene.mutable_grains()->set_count(250);
  scene.mutable_accuracy()->set_mu_eff_abs(0.006);
  // Statistics 20x too small: the model believes the shortest strain is enough.
  v1::CostAndErrorModel model = accuracy::default_model();
  model.mutable_mu_eff()->set_statistics(0.025);
  model.mutable_mu_eff()->set_finite_size(0.1);  // and no finite-size bias to speak of
  const v1::Quote quote = accuracy::quote_scene(scene, model);
  EXPECT_DOUBLE_EQ(quote.strain(), 2.0);
  const v1::Summary s = run(scene, model).summary;
  ASSERT_EQ(s.status(), "ok");
  EXPECT_DOUBLE_EQ(s.planned_strain(), 2.0);
  EXPECT_GT(s.strain(), 2.0 + 0.1) << "the run did not extend its strain";
  EXPECT_LE(s.strain(), 2.0 * model.max_strain_extension() + 0.05);
  // Either the target was reached or the cap was: never a silent miss.
  if (!s.accuracy_met()) {
    EXPECT_NEAR(s.strain(), 2.0 * model.max_strain_extension(), 0.05);
  }
  std::cout << "extended from 2 to " << s.strain() << ": mu_eff_err " << s.mu_eff_err() << ", met "
            << s.accuracy_met() << "\n";
}

}  // namespace
}  // namespace meniscus
