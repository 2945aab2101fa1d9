// Values that leave the physics meaningless (a mass that overflows, a confinement no grain bears,
// a contact stiffer than any clock resolves) are refused before any step, each naming the field
// that holds the value, not a field whose derived number went wrong later.
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <string>
#include <vector>

#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "support/input_error.hpp"
#include "support/meaningless_values.hpp"

namespace meniscus {
namespace {

using test_support::field_of_error;

// The project's quick dry scene (examples/scenes/dry-quick.json) with one field replaced.
v1::Scene dry_scene() {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/dry-quick.json");
}
v1::Scene wet_scene() {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/wet-quick.json");
}

std::string refused_field(const v1::Scene& scene) {
  return field_of_error([&] { (void)scene::plan_run(scene, 1); });
}

TEST(MeaninglessValues, EachIsRefusedByItsFieldAtOnce) {
  for (const test_support::MeaninglessValue& c : test_support::kMeaninglessValues) {
    SCOPED_TRACE(c.label);
    const v1::Scene scene = test_support::scene_with(c);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(refused_field(scene), c.field);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  }
}

// A value echoed in a message keeps its escape codes out of the terminal.
TEST(MeaninglessValues, AnEchoedValueHasItsControlCharactersEscaped) {
  v1::Scene s = wet_scene();
  s.mutable_effects()->mutable_capillary()->set_law("\x1b[31mx");
  const std::string error = test_support::error_text([&] { (void)scene::plan_run(s, 1); });
  EXPECT_EQ(error, R"(effects.capillary.law: must be "maugis" or "willett" (got "\x1b[31mx"))");
}

// A Young modulus that a stiffness level replaces does not matter; kappa is then the level's.
TEST(MeaninglessValues, AYoungModulusReplacedByAStiffnessLevelIsAccepted) {
  v1::Scene s = dry_scene();
  s.mutable_material()->set_young_modulus_pa(1e300);
  EXPECT_NEAR(scene::plan_run(s, 1).kappa, 1e4, 1e-6);
}

// Real materials at their real stiffness stay within the bounds: polystyrene at 129 Pa (kappa
// ~1e5), steel at 0.01 Pa (kappa ~ 7e8).
TEST(MeaninglessValues, RealStiffnessesAreAccepted) {
  v1::Scene s = dry_scene();
  s.mutable_material()->clear_stiffness_level();
  EXPECT_NEAR(scene::plan_run(s, 1).kappa, 9.6e4, 0.1e4);
  s.mutable_material()->set_young_modulus_pa(2e11);
  s.mutable_material()->set_poisson_ratio(0.3);
  s.mutable_shear()->set_normal_stress_pa(0.01);
  EXPECT_NO_THROW((void)scene::plan_run(s, 1));
}

}  // namespace
}  // namespace meniscus
