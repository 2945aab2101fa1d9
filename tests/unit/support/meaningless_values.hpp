#pragma once
// Values that leave a scene's physics meaningless, each with the field its refusal must name:
// shared by the planner's test (tests/unit/scene) and the CLI's (tests/integration/cli).
#include <limits>
#include <string>

#include "meniscus/scene/scene_io.hpp"

namespace meniscus::test_support {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One value replaced in the dry (or, for the liquid's fields, the wet) quick scene.
struct MeaninglessValue {
  const char* label;
  bool wet;
  void (*edit)(v1::Scene&);
  const char* field;  // the field the refusal must name
};

inline const MeaninglessValue kMeaninglessValues[] = {
    {"diameter 1e300", false, [](v1::Scene& s) { s.mutable_grains()->set_diameter_m(1e300); },
     "grains.diameter_m"},
    {"diameter 1e-300", false, [](v1::Scene& s) { s.mutable_grains()->set_diameter_m(1e-300); },
     "grains.diameter_m"},
    {"diameter NaN", false, [](v1::Scene& s) { s.mutable_grains()->set_diameter_m(kNaN); },
     "grains.diameter_m"},
    {"density 1e300", false, [](v1::Scene& s) { s.mutable_grains()->set_density_kg_m3(1e300); },
     "grains.density_kg_m3"},
    {"density 1e-300", false, [](v1::Scene& s) { s.mutable_grains()->set_density_kg_m3(1e-300); },
     "grains.density_kg_m3"},
    {"normal stress 1e300", false,
     [](v1::Scene& s) { s.mutable_shear()->set_normal_stress_pa(1e300); },
     "shear.normal_stress_pa"},
    {"normal stress infinite", false,
     [](v1::Scene& s) { s.mutable_shear()->set_normal_stress_pa(kInfinity); },
     "shear.normal_stress_pa"},
    {"reduced pressure 1e300", true,
     [](v1::Scene& s) { s.mutable_shear()->set_reduced_pressure(1e300); },
     "shear.reduced_pressure"},
    {"Young modulus 1e300 without a stiffness level", false,
     [](v1::Scene& s) {
       s.mutable_material()->clear_stiffness_level();
       s.mutable_material()->set_young_modulus_pa(1e300);
     },
     "material.young_modulus_pa"},
    {"Young modulus 1 Pa without a stiffness level (kappa < 10)", false,
     [](v1::Scene& s) {
       s.mutable_material()->clear_stiffness_level();
       s.mutable_material()->set_young_modulus_pa(1.0);
     },
     "material.young_modulus_pa"},
    {"stiffness level 1e300", false,
     [](v1::Scene& s) { s.mutable_material()->set_stiffness_level(1e300); },
     "material.stiffness_level"},
    {"inertial number 1e300", false,
     [](v1::Scene& s) { s.mutable_shear()->set_inertial_number(1e300); }, "shear.inertial_number"},
    {"surface tension 1e300", true,
     [](v1::Scene& s) { s.mutable_effects()->mutable_capillary()->set_surface_tension_n_m(1e300); },
     "effects.capillary.surface_tension_n_m"},
    {"viscosity 1e300", true,
     [](v1::Scene& s) { s.mutable_effects()->mutable_viscous_bridge()->set_viscosity_pa_s(1e300); },
     "effects.viscous_bridge.viscosity_pa_s"},
};

// The project's quick dry or wet scene (examples/scenes) with the value put in.
inline v1::Scene scene_with(const MeaninglessValue& value) {
  v1::Scene scene = scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/" +
                                           (value.wet ? "wet" : "dry") + "-quick.json");
  value.edit(scene);
  return scene;
}

}  // namespace meniscus::test_support
