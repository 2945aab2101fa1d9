// The steps a scene needs, counted without integer overflow (a time step of 1e-30 s needs ~1e29
// steps, which the daemon once reported as -9223372036854775808), and the limit shared by
// `meniscus run --max-steps` and meniscusd's max_steps.
#include "meniscus/scene/step_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

scene::RunPlan dry_plan(double timestep_s) {
  v1::Scene s =
      scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/dry-quick.json");
  s.mutable_run()->clear_timestep_fraction();
  s.mutable_run()->set_timestep_s(timestep_s);
  return scene::plan_run(s, 1);
}

TEST(StepCountText, WholeBelowTwoToThe53AndScientificAbove) {
  EXPECT_EQ(scene::step_count_text(2'000'000), "2000000");
  EXPECT_EQ(scene::step_count_text(9007199254740991.0), "9007199254740991");
  EXPECT_EQ(scene::step_count_text(8.6e27), "8.6e+27");
  EXPECT_EQ(scene::step_count_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(scene::step_count_text(std::nan("")), "nan");
}

TEST(StepLimits, AQuickSceneIsWithinTheDefaultLimit) {
  const scene::RunPlan plan = scene::plan_run(
      scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/dry-quick.json"), 1);
  EXPECT_FALSE(scene::step_limit_excess(plan, scene::kDefaultMaxSteps));
  EXPECT_GT(scene::sheared_steps(plan), 1e3);
  EXPECT_LT(scene::sheared_steps(plan), 1e6);
}

TEST(StepLimits, ATimestepOf1e12IsOverTheDefaultLimit) {
  const scene::RunPlan plan = dry_plan(1e-12);
  const auto excess = scene::step_limit_excess(plan, scene::kDefaultMaxSteps);
  ASSERT_TRUE(excess);
  EXPECT_NE(excess->find("the sheared run needs about 85457221056 steps"), std::string::npos)
      << *excess;
  EXPECT_NE(excess->find("over the limit max_steps = 2000000000"), std::string::npos) << *excess;
}

TEST(StepLimits, ATimestepOf1e30IsCountedWithoutOverflow) {
  const auto excess = scene::step_limit_excess(dry_plan(1e-30), scene::kDefaultMaxSteps);
  ASSERT_TRUE(excess);
  EXPECT_NE(excess->find("needs about 8.5e+28 steps"), std::string::npos) << *excess;
  EXPECT_EQ(excess->find("-9223372036854775808"), std::string::npos) << *excess;
}

// A short sheared run whose preparation (400 inertial times by default) is over the limit.
TEST(StepLimits, ThePreparationIsBoundedToo) {
  const scene::RunPlan plan = dry_plan(1e-7);
  const double sheared = scene::sheared_steps(plan);
  const double preparation = scene::preparation_steps(plan);
  ASSERT_LT(sheared, preparation);
  const auto limit = static_cast<std::uint64_t>(std::ceil(sheared));
  const auto excess = scene::step_limit_excess(plan, limit);
  ASSERT_TRUE(excess);
  EXPECT_NE(excess->find("the preparation may need up to " + scene::step_count_text(preparation) +
                         " steps"),
            std::string::npos)
      << *excess;
  EXPECT_NE(excess->find("preparation.max_time_over_inertial"), std::string::npos);
  EXPECT_FALSE(scene::step_limit_excess(plan, static_cast<std::uint64_t>(preparation)));
}

}  // namespace
}  // namespace meniscus
