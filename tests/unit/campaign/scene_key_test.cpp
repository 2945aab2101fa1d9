// The reuse key: the same scene gives the same key, any change of a field another.
#include "meniscus/campaign/scene_key.hpp"

#include <gtest/gtest.h>

#include <set>

#include "campaign_text.hpp"

namespace meniscus::campaign {
namespace {

v1::Scene base() {
  return testing::parse(testing::sample_campaign(R"("base_scene": {"shear":
      {"inertial_number": 0.05, "reduced_pressure": 2}}, "grid": {})"))
      .base;
}

TEST(SceneKey, TheSameSceneGivesTheSameKey) {
  const v1::Scene a = base();
  const v1::Scene b = base();  // built again, from the same files
  EXPECT_EQ(scene_key(a), scene_key(b));
  EXPECT_EQ(scene_key(a).size(), 64u);  // BLAKE2b-256, hex
}

TEST(SceneKey, TheNameIsNotPartOfTheKey) {
  v1::Scene renamed = base();
  renamed.set_name("another campaign's cell");
  EXPECT_EQ(scene_key(renamed), scene_key(base()));
}

TEST(SceneKey, AnyFieldChangeGivesAnotherKey) {
  std::vector<v1::Scene> changed(7, base());
  changed[0].mutable_shear()->set_inertial_number(0.050000001);
  changed[1].mutable_shear()->set_reduced_pressure(3);
  changed[2].mutable_effects()->mutable_capillary()->set_liquid_content(0.075);
  changed[3].mutable_grains()->set_count(401);
  changed[4].mutable_run()->set_seed(2);
  changed[5].mutable_material()->set_friction(0.3);
  changed[6].mutable_accuracy()->set_mu_eff_abs(0.01);
  std::set<std::string> keys = {scene_key(base())};
  for (const auto& scene : changed) keys.insert(scene_key(scene));
  EXPECT_EQ(keys.size(), changed.size() + 1);
}

}  // namespace
}  // namespace meniscus::campaign
