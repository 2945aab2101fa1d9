// Bad scenes are refused with an InputError that names the offending field (issue 2, issue 3:
// "a bad scene names the field and the reason"), and `meniscus run` exits with code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

// A valid dry scene as text; each argument replaces one part of it (extra grain fields, the shear
// block, an effects block, extra run fields, the grain count).
std::string scene_json(
    const std::string& grains_extra = "",
    const std::string& shear = R"("inertial_number": 0.05, "normal_stress_pa": 129.4)",
    const std::string& effects = "", const std::string& run_extra = "",
    const std::string& count = "200") {
  std::string s = R"({
  "name": "validation case",
  "grains": { "count": )" +
                  count + R"(, "diameter_m": 0.0005, "polydispersity": 0.05,
              "density_kg_m3": 1050 )" +
                  grains_extra + R"( },
  "material": { "young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": 0.09,
                "restitution": 0.5, "stiffness_level": 1e4 },)";
  if (!effects.empty()) s += R"( "effects": { )" + effects + " },";
  s += R"( "shear": { )" + shear + R"( },
  "run": { "strain": 1, "seed": 1 )" +
       run_extra + R"( }
})";
  return s;
}

const std::string kCapillary =
    R"("capillary": { "surface_tension_n_m": 0.0206, "contact_angle_deg": 3,
                      "liquid_content": 0.03 })";

void validate(const std::string& json) {
  const v1::Scene scene = scene::parse_scene_json(json, "scene");
  (void)scene::plan_run(scene, 1);
}

struct BadScene {
  std::string label;
  std::string json;
  std::string field;                  // expected InputError::field(), or "" to skip that check
  std::vector<std::string> mentions;  // words the message must contain
};

std::vector<BadScene> bad_scenes() {
  return {
      {"unknown field", scene_json(R"(, "colour": "red")"), "", {"colour"}},
      {"negative count",
       scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)", "", "", "-5"),
       "",
       {"count"}},
      {"zero count",
       scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)", "", "", "0"),
       "grains.count",
       {"grains.count"}},
      {"both inertial_number and shear_rate_per_s",
       scene_json("",
                  R"("inertial_number": 0.05, "shear_rate_per_s": 10, "normal_stress_pa": 129.4)"),
       "shear.inertial_number",
       {"inertial_number", "shear_rate_per_s"}},
      {"neither inertial_number nor shear_rate_per_s",
       scene_json("", R"("normal_stress_pa": 129.4)"),
       "shear.inertial_number",
       {"inertial_number", "shear_rate_per_s"}},
      {"dry scene without normal stress",
       scene_json("", R"("inertial_number": 0.05)"),
       "shear.normal_stress_pa",
       {"normal_stress_pa"}},
      {"reduced_pressure without capillary",
       scene_json("", R"("inertial_number": 0.05, "reduced_pressure": 1.0)"),
       "shear.reduced_pressure",
       {"reduced_pressure", "capillary"}},
      {"timestep_fraction above the stability bound",
       scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)", "",
                  R"(, "timestep_fraction": 0.3)"),
       "run.timestep_fraction",
       {"timestep_fraction", "0.25"}},
      {"viscous_bridge without capillary",
       scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)",
                  R"("viscous_bridge": { "viscosity_pa_s": 0.05 })"),
       "effects.viscous_bridge",
       {"viscous_bridge", "capillary"}},
      {"gravity in the periodic cell",
       scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)",
                  R"("gravity": { "acceleration_m_s2": [0, -9.81, 0] })"),
       "effects.gravity",
       {"gravity"}},
      {"both normal_stress_pa and reduced_pressure (wet)",
       scene_json("",
                  R"("inertial_number": 0.05, "normal_stress_pa": 129.4, "reduced_pressure": 1)",
                  kCapillary),
       "shear.reduced_pressure",
       {"reduced_pressure", "normal_stress_pa"}},
  };
}

TEST(SceneValidation, TheBaseSceneIsValid) {
  EXPECT_NO_THROW(validate(scene_json()));
  EXPECT_NO_THROW(
      validate(scene_json("", R"("inertial_number": 0.05, "reduced_pressure": 1.0)", kCapillary)));
  // The bound itself is allowed (physics.md section 5: refuse only above it).
  EXPECT_NO_THROW(validate(scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)",
                                      "", R"(, "timestep_fraction": 0.25)")));
}

TEST(SceneValidation, EachBadSceneNamesTheField) {
  for (const BadScene& bad : bad_scenes()) {
    SCOPED_TRACE(bad.label);
    try {
      validate(bad.json);
      ADD_FAILURE() << "accepted: " << bad.json;
    } catch (const InputError& e) {
      const std::string what = e.what();
      std::cout << bad.label << " -> field \"" << e.field() << "\": " << what << "\n";
      if (!bad.field.empty()) {
        EXPECT_EQ(e.field(), bad.field) << what;
      }
      for (const std::string& word : bad.mentions)
        EXPECT_NE(what.find(word), std::string::npos)
            << "message \"" << what << "\" lacks " << word;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
    }
  }
}

TEST(SceneValidation, CliExitsWithCodeTwoOnABadScene) {
#ifndef MENISCUS_CLI_PATH
  GTEST_SKIP() << "the meniscus CLI is not part of this build";
#else
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("dem_tests_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path scene = dir / "bad.json";
  std::ofstream(scene) << scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)",
                                     "", R"(, "timestep_fraction": 0.3)");
  const std::string log = (dir / "stderr.txt").string();
  const std::string command = std::string(MENISCUS_CLI_PATH) + " run " + scene.string() +
                              " --out " + (dir / "out").string() + " --quiet 2> " + log;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("timestep_fraction"), std::string::npos) << text;
  EXPECT_NE(text.find("0.25"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
#endif
}

}  // namespace
}  // namespace meniscus

namespace meniscus {
namespace {

// The derived numbers of a valid scene (physics.md sections 1 and 5), recomputed here.
TEST(ScenePlan, DerivedNumbersFollowPhysicsMd) {
  const scene::RunPlan plan = scene::plan_run(scene::parse_scene_json(scene_json()), 2);
  const double d = 5e-4, rho = 1050, sigma = 129.4, nu = 0.35, kappa = 1e4, f = 0.05;
  // I = gamma_dot d / sqrt(sigma_n / rho).
  EXPECT_NEAR(plan.shear_rate_per_s, 0.05 * std::sqrt(sigma / rho) / d,
              1e-12 * plan.shear_rate_per_s);
  EXPECT_NEAR(plan.inertial_number, 0.05, 1e-15);
  EXPECT_NEAR(plan.inertial_time_s, d * std::sqrt(rho / sigma), 1e-12 * plan.inertial_time_s);
  // kappa = (E / (1 - nu^2) / sigma_n)^(2/3): stiffness_level sets E.
  const double young = sigma * std::pow(kappa, 1.5) * (1 - nu * nu);
  EXPECT_NEAR(plan.engine.contact.young_modulus_pa, young, 1e-12 * young);
  EXPECT_NEAR(plan.kappa, kappa, 1e-9 * kappa);
  // dt = f sqrt(m_min / k_ref), k_ref = 2 E* sqrt(R* delta_ref) at F_H(delta_ref) = sigma_n d^2
  // (dry), R* = d/4 for two mean grains, m_min of the smallest grain d (1 - sqrt(3) p).
  const double e_star = young / (2 * (1 - nu * nu));
  const double r_star = d / 4;
  const double delta_ref =
      std::pow(sigma * d * d / (4.0 / 3.0 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
  const double k_ref = 2 * e_star * std::sqrt(r_star * delta_ref);
  const double d_min = d * (1 - std::sqrt(3.0) * 0.05);
  const double m_min = rho * kPi * d_min * d_min * d_min / 6;
  EXPECT_NEAR(plan.reference_stiffness_n_m, k_ref, 1e-12 * k_ref);
  EXPECT_NEAR(plan.timestep_s, f * std::sqrt(m_min / k_ref), 1e-12 * plan.timestep_s);
  EXPECT_EQ(plan.timestep_fraction, f);
  EXPECT_EQ(plan.engine.integration.threads, 2);
  // Restitution 0.5 becomes the Hertz damping ratio.
  EXPECT_NEAR(plan.engine.contact.damping_ratio, 0.196682, 1e-6);
  EXPECT_EQ(plan.engine.shear.mode, dem::CellMode::kPressure);
  EXPECT_FALSE(plan.reduced_pressure.has_value());
}

// timestep_s instead of timestep_fraction: accepted up to the bound, refused above it with a
// message that gives the largest allowed step (issue 2).
TEST(ScenePlan, TimestepInSecondsIsCheckedAgainstTheSameBound) {
  const scene::RunPlan reference = scene::plan_run(scene::parse_scene_json(scene_json()), 1);
  const double bound = reference.timestep_s / reference.timestep_fraction * 0.25;
  const auto with_step = [](double dt) {
    std::ostringstream run;
    run.precision(17);
    run << ", \"timestep_s\": " << dt;
    return scene_json("", R"("inertial_number": 0.05, "normal_stress_pa": 129.4)", "", run.str());
  };
  const scene::RunPlan ok = scene::plan_run(scene::parse_scene_json(with_step(0.99 * bound)), 1);
  EXPECT_NEAR(ok.timestep_fraction, 0.2475, 1e-9);
  try {
    (void)scene::plan_run(scene::parse_scene_json(with_step(1.2 * bound)), 1);
    ADD_FAILURE() << "a step above the bound was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "run.timestep_s");
    EXPECT_NE(std::string(e.what()).find("largest allowed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace meniscus
