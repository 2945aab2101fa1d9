// Issue 7: of 10 accuracy-targeted runs (dry and wet, I = 0.05, five targets on mu_eff, each
// with its own seed), at least 8 meet their target: the measured standard error of mu_eff is
// within it. The table printed is the record for docs/accuracy.md.
#include <gtest/gtest.h>

#include <iostream>

#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

v1::Scene targeted(const std::string& base_file, double target, std::uint32_t seed) {
  v1::Scene s = scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/" + base_file);
  s.mutable_grains()->clear_count();
  s.mutable_run()->clear_strain();
  s.mutable_run()->clear_timestep_fraction();
  s.mutable_material()->clear_stiffness_level();
  s.mutable_run()->set_seed(seed);
  s.mutable_accuracy()->set_mu_eff_abs(target);
  return s;
}

TEST(AccuracyValidation, AtLeastEightOfTenTargetedRunsMeetTheirTarget) {
  int met = 0, extended = 0, runs = 0;
  std::uint32_t seed = 100;
  std::cout << "| scene | target | N | planned strain | strain | mu_eff | mu_eff_err | met | "
               "predicted CPU s | CPU s |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | "
               "--- |\n";
  for (const char* base : {"dry-quick.json", "wet-quick.json"}) {
    for (double target : {0.03, 0.02, 0.015, 0.01, 0.008}) {
      runner::RunOptions options;
      options.threads = 1;
      const v1::Summary s = runner::run_scene(targeted(base, target, ++seed), options).summary;
      ASSERT_EQ(s.status(), "ok");
      ++runs;
      met += s.accuracy_met() ? 1 : 0;
      extended += s.strain() > s.planned_strain() + 1e-6 ? 1 : 0;
      std::cout << "| " << base << " | " << target << " | " << s.particles() << " | "
                << s.planned_strain() << " | " << s.strain() << " | " << s.mu_eff() << " | "
                << s.mu_eff_err() << " | " << (s.accuracy_met() ? "yes" : "no") << " | "
                << s.predicted_cpu_s() << " | " << s.cpu_s() << " |" << std::endl;
    }
  }
  std::cout << met << " of " << runs << " met their target; " << extended
            << " extended their strain to get there\n";
  EXPECT_GE(met, 8);
}

}  // namespace
}  // namespace meniscus
