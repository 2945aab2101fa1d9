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

struct Meaningless {
  std::string label;
  v1::Scene scene;
  std::string field;
};

std::vector<Meaningless> cases() {
  std::vector<Meaningless> out;
  auto add = [&out](std::string label, v1::Scene scene, std::string field) {
    out.push_back({std::move(label), std::move(scene), std::move(field)});
  };
  v1::Scene s = dry_scene();
  s.mutable_grains()->set_diameter_m(1e300);
  add("diameter 1e300", s, "grains.diameter_m");
  s = dry_scene();
  s.mutable_grains()->set_diameter_m(1e-300);
  add("diameter 1e-300", s, "grains.diameter_m");
  s = dry_scene();
  s.mutable_grains()->set_density_kg_m3(1e300);
  add("density 1e300", s, "grains.density_kg_m3");
  s = dry_scene();
  s.mutable_grains()->set_density_kg_m3(1e-300);
  add("density 1e-300", s, "grains.density_kg_m3");
  s = dry_scene();
  s.mutable_shear()->set_normal_stress_pa(1e300);
  add("normal stress 1e300", s, "shear.normal_stress_pa");
  s = wet_scene();
  s.mutable_shear()->set_reduced_pressure(1e300);
  add("reduced pressure 1e300", s, "shear.reduced_pressure");
  s = dry_scene();
  s.mutable_material()->clear_stiffness_level();
  s.mutable_material()->set_young_modulus_pa(1e300);
  add("Young modulus 1e300 without a stiffness level", s, "material.young_modulus_pa");
  s = dry_scene();
  s.mutable_material()->clear_stiffness_level();
  s.mutable_material()->set_young_modulus_pa(1.0);
  add("Young modulus 1 Pa without a stiffness level (kappa < 10)", s, "material.young_modulus_pa");
  s = dry_scene();
  s.mutable_material()->set_stiffness_level(1e300);
  add("stiffness level 1e300", s, "material.stiffness_level");
  s = dry_scene();
  s.mutable_shear()->set_inertial_number(1e300);
  add("inertial number 1e300", s, "shear.inertial_number");
  s = wet_scene();
  s.mutable_effects()->mutable_capillary()->set_surface_tension_n_m(1e300);
  add("surface tension 1e300", s, "effects.capillary.surface_tension_n_m");
  s = wet_scene();
  s.mutable_effects()->mutable_viscous_bridge()->set_viscosity_pa_s(1e300);
  add("viscosity 1e300", s, "effects.viscous_bridge.viscosity_pa_s");
  s = dry_scene();
  s.mutable_grains()->set_diameter_m(std::numeric_limits<double>::quiet_NaN());
  add("diameter NaN", s, "grains.diameter_m");
  s = dry_scene();
  s.mutable_shear()->set_normal_stress_pa(std::numeric_limits<double>::infinity());
  add("normal stress infinite", s, "shear.normal_stress_pa");
  return out;
}

TEST(MeaninglessValues, EachIsRefusedByItsFieldAtOnce) {
  for (const Meaningless& c : cases()) {
    SCOPED_TRACE(c.label);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(refused_field(c.scene), c.field);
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
