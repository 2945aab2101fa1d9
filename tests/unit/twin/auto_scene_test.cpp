// The auto-simulation scene: valid for the engine's planner, at the experiment's state.
#include "meniscus/twin/auto_scene.hpp"

#include <gtest/gtest.h>

#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/twin/comparator.hpp"

namespace meniscus::twin {
namespace {

SampleDescription lab_sample() {
  SampleDescription s;
  s.name = "PS500 eps 0.03";
  s.grain_diameter_m = 0.0005;
  s.grain_diameter_std_over_mean = 0.05;
  s.grain_density_kg_m3 = 1050;
  s.intergranular_friction = 0.09;
  s.liquid = LiquidDescription{"silicone oil", 0.0206, 0.05, 3};
  s.liquid_content = 0.03;
  return s;
}

TEST(AutoScene, QuickWetSceneRunsAtTheExperimentState) {
  const v1::Scene scene =
      auto_simulation_scene(lab_sample(), {0.034, 4.83, std::nullopt}, AccuracyPreset::kQuick);
  const scene::RunPlan plan = scene::plan_run(scene, 1);
  EXPECT_NEAR(plan.inertial_number, 0.034, 1e-12);
  ASSERT_TRUE(plan.reduced_pressure);
  EXPECT_NEAR(*plan.reduced_pressure, 4.83, 1e-9);
  EXPECT_EQ(scene.grains().count(), 400u);
  EXPECT_DOUBLE_EQ(scene.grains().polydispersity(), 0.05);
  EXPECT_DOUBLE_EQ(scene.effects().capillary().liquid_content(), 0.03);
  EXPECT_LE(plan.strain, 3.0);
  // The scene describes the same material, so its result will match the experiment.
  EXPECT_TRUE(same_material(material_of(lab_sample()), material_of(scene), {}));
}

TEST(AutoScene, StandardIsLargerAndDrySamplesUseSigmaN) {
  SampleDescription dry = lab_sample();
  dry.liquid.reset();
  dry.liquid_content = 0;
  const v1::Scene scene =
      auto_simulation_scene(dry, {0.01, std::nullopt, 500.0}, AccuracyPreset::kStandard);
  EXPECT_FALSE(scene.effects().has_capillary());
  EXPECT_DOUBLE_EQ(scene.shear().normal_stress_pa(), 500.0);
  EXPECT_GT(scene.grains().count(), 400u);
  EXPECT_NO_THROW(scene::plan_run(scene, 1));
  EXPECT_THROW(auto_simulation_scene(dry, {0.01, 4.0, std::nullopt}, AccuracyPreset::kQuick),
               InputError);
}

TEST(AutoScene, PresetNames) {
  EXPECT_EQ(parse_accuracy_preset("quick"), AccuracyPreset::kQuick);
  EXPECT_EQ(parse_accuracy_preset("standard"), AccuracyPreset::kStandard);
  EXPECT_FALSE(parse_accuracy_preset("off"));
  EXPECT_EQ(accuracy_preset_name(AccuracyPreset::kStandard), "standard");
}

}  // namespace
}  // namespace meniscus::twin
