// Hard cases stay numerically stable. Each case starts from a small quick scene and changes one
// knob; the short runs assert: every reported number finite, the largest overlap below a bound,
// the mean sigma_yy over the second half of the run within the cell control's tolerance of the
// target, and the energy balance closed (work done by the cell = dissipated + change of stored
// energy, within 2 %), as the engine's energy audit books it.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cmath>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace {

using meniscus::runner::RunResult;

struct HardCase {
  const char* name;
  std::string scene_json;
  double max_overlap_over_d;  // bound on the largest overlap
  double stress_tolerance;    // relative, on the mean sigma_yy of the run's second half
};

// ctest lists each case by its name, not by its bytes.
void PrintTo(const HardCase& c, std::ostream* out) {
  *out << c.name;
}

std::string dry(const std::string& grains, const std::string& material, const std::string& shear,
                const std::string& run, const std::string& extra = "") {
  return R"({"name": "hard", "grains": {)" + grains + R"(}, "material": {)" + material +
         R"(}, "shear": {)" + shear + R"(}, "run": {)" + run + "}" + extra + "}";
}

const std::string kGrains =
    R"("count": 250, "diameter_m": 0.0005, "polydispersity": 0.05, "density_kg_m3": 1050)";
const std::string kMaterial =
    R"("young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": 0.09, "restitution": 0.5,
       "stiffness_level": 1e4)";
const std::string kShear = R"("inertial_number": 0.05, "normal_stress_pa": 129.4)";
const std::string kRun = R"("strain": 0.3, "seed": 3, "sample_every_strain": 0.01)";
const std::string kCapillary =
    R"(, "effects": {"capillary": {"surface_tension_n_m": 0.0206, "contact_angle_deg": 3,
       "liquid_content": 0.03}})";

std::string with(std::string base, const std::string& from, const std::string& to) {
  const auto at = base.find(from);
  if (at == std::string::npos) throw std::logic_error("test setup: no '" + from + "' in scene");
  return base.replace(at, from.size(), to);
}

std::vector<HardCase> hard_cases() {
  const std::string base = dry(kGrains, kMaterial, kShear, kRun);
  const std::string wet_shear = R"("inertial_number": 0.05, "reduced_pressure": 1.0)";
  // Overlap bounds: at kappa = 1e4 the typical deflection is ~1e-4 d; 2 % of d leaves a wide
  // margin for collisions while catching an exploding contact. The stress tolerance is looser
  // where the run is short against its fluctuations (a 250-grain cell at I = 0.5 fluctuates by
  // tens of percent between samples).
  return {
      {"strong_cohesion_p01",
       dry(kGrains, kMaterial, R"("inertial_number": 0.05, "reduced_pressure": 0.1)", kRun,
           kCapillary),
       0.02, 0.10},
      {"strong_cohesion_p005",
       dry(kGrains, kMaterial, R"("inertial_number": 0.05, "reduced_pressure": 0.05)", kRun,
           kCapillary),
       0.02, 0.10},
      {"quasistatic_i1e-4",
       dry(kGrains, kMaterial, R"("inertial_number": 1e-4, "reduced_pressure": 1.0)",
           R"("strain": 0.002, "seed": 3, "sample_every_strain": 0.0001)", kCapillary),
       0.02, 0.05},
      {"real_stiffness_kappa1e5",
       dry(kGrains, R"("young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": 0.09,
                       "restitution": 0.5)",
           R"("inertial_number": 0.01, "reduced_pressure": 0.5)",
           R"("strain": 0.02, "seed": 3, "sample_every_strain": 0.001)", kCapillary),
       0.02, 0.05},
      {"frictionless", with(base, R"("friction": 0.09)", R"("friction": 0.0)"), 0.02, 0.10},
      {"friction_1", with(base, R"("friction": 0.09)", R"("friction": 1.0)"), 0.02, 0.10},
      {"polydispersity_03", with(base, R"("polydispersity": 0.05)", R"("polydispersity": 0.3)"),
       0.02, 0.10},
      {"restitution_001", with(base, R"("restitution": 0.5)", R"("restitution": 0.01)"), 0.02,
       0.10},
      {"restitution_099", with(base, R"("restitution": 0.5)", R"("restitution": 0.99)"), 0.02,
       0.10},
      {"denser_than_jamming",
       dry(kGrains, kMaterial, kShear, kRun,
           R"(, "preparation": {"initial_solid_fraction": 0.72})"),
       0.02, 0.10},
      {"collisional_i05",
       dry(kGrains, kMaterial, R"("inertial_number": 0.5, "normal_stress_pa": 129.4)",
           R"("strain": 1.0, "seed": 3, "sample_every_strain": 0.02)"),
       0.05, 0.30},
      {"timestep_fraction_02",
       dry(kGrains, kMaterial, kShear, R"("strain": 0.3, "seed": 3, "sample_every_strain": 0.01,
                                          "timestep_fraction": 0.2)"),
       0.02, 0.10},
      {"wet_reference_state", dry(kGrains, kMaterial, wet_shear, kRun, kCapillary), 0.02, 0.10},
  };
}

class HardCaseTest : public ::testing::TestWithParam<HardCase> {};

TEST_P(HardCaseTest, StaysStable) {
  const HardCase& c = GetParam();
  const auto scene = meniscus::scene::parse_scene_json(c.scene_json, c.name);
  meniscus::runner::RunOptions options;
  options.energy_audit = true;
  const RunResult result = meniscus::runner::run_scene(scene, options);
  const auto& s = result.summary;
  ASSERT_EQ(s.status(), "ok");
  ASSERT_GE(result.series.size(), 4u);

  for (double v : {s.mu_eff(), s.mu_eff_err(), s.solid_fraction(), s.coordination(),
                   s.measured_normal_stress_pa(), s.shear_stress_pa(), s.cell_height_m(),
                   s.max_overlap_over_d(), s.kappa(), s.timestep_s()}) {
    EXPECT_TRUE(std::isfinite(v));
  }
  for (const auto& row : result.series) {
    for (double v : {row.mu_eff, row.solid_fraction, row.normal_stress_pa, row.shear_stress_pa,
                     row.cell_height_m, row.kinetic_energy_j, row.max_overlap_over_d}) {
      ASSERT_TRUE(std::isfinite(v)) << "at strain " << row.strain;
    }
  }
  EXPECT_LT(s.max_overlap_over_d(), c.max_overlap_over_d);

  // Mean sigma_yy of the second half: the first half holds the start-up transient.
  double sum = 0;
  const std::size_t half = result.series.size() / 2;
  for (std::size_t i = half; i < result.series.size(); ++i)
    sum += result.series[i].normal_stress_pa;
  const double mean = sum / (result.series.size() - half);
  EXPECT_NEAR(mean / s.normal_stress_pa(), 1.0, c.stress_tolerance);

  ASSERT_TRUE(s.has_energy_balance_error());
  EXPECT_GT(s.energy_boundary_work_j(), 0);
  EXPECT_LT(s.energy_balance_error(), 0.02)
      << "work " << s.energy_boundary_work_j() << " J, dissipated " << s.energy_dissipated_j()
      << " J, stored change " << s.energy_stored_change_j() << " J";
  std::cout << c.name << ": mu_eff " << s.mu_eff() << ", phi " << s.solid_fraction()
            << ", max overlap/d " << s.max_overlap_over_d() << ", sigma_yy/sigma_n "
            << mean / s.normal_stress_pa() << ", energy balance error " << s.energy_balance_error()
            << "\n";
}

INSTANTIATE_TEST_SUITE_P(Hard, HardCaseTest, ::testing::ValuesIn(hard_cases()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A step above the stability bound is refused by the scene layer, and by the CLI with exit 2 and
// a message that gives the largest allowed value.
TEST(HardCaseLimits, TimestepAboveTheBoundIsRefused) {
  const std::string json =
      dry(kGrains, kMaterial, kShear, R"("strain": 0.3, "timestep_fraction": 0.3)");
  const auto scene = meniscus::scene::parse_scene_json(json, "too-large-step");
  try {
    meniscus::runner::run_scene(scene, {});
    FAIL() << "a timestep fraction of 0.3 was accepted";
  } catch (const meniscus::InputError& e) {
    EXPECT_EQ(e.field(), "run.timestep_fraction");
    EXPECT_NE(std::string(e.what()).find("0.25"), std::string::npos) << e.what();
  }
  const std::string path = ::testing::TempDir() + "too-large-step.json";
  { std::ofstream(path) << json; }
  const std::string command = std::string(MENISCUS_BINARY_DIR) + "/clients/meniscus/meniscus run " +
                              path + " --out " + ::testing::TempDir() +
                              "too-large-step-out --quiet 2> " + path + ".err";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream err(path + ".err");
  const std::string message((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(message.find("largest allowed value is 0.25"), std::string::npos) << message;
}

}  // namespace
