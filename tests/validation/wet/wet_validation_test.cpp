// Validation of the wet physics against the seed paper's trends (Badetti et al. 2018, Fig. 6-8:
// mu_eff rises and phi falls as P* decreases; wet grains pack looser than dry ones in the
// quasistatic limit) and against the dry limit (P* -> infinity). Long: label `validation`.
// The numbers are printed for docs/validation.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include <cmath>
#include <iostream>
#include <string>

#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace {

// 2 threads by default; MENISCUS_VALIDATION_THREADS overrides it (results do not depend on it;
// on a loaded machine one thread avoids the barrier stalls of an oversubscribed OpenMP team).
int validation_threads() {
  const char* env = std::getenv("MENISCUS_VALIDATION_THREADS");
  return env ? std::max(1, std::atoi(env)) : 2;
}

using meniscus::v1::Summary;

std::string scene(const std::string& shear, bool wet, double strain, int count = 500) {
  const std::string capillary =
      R"("effects": {"capillary": {"surface_tension_n_m": 0.0206, "contact_angle_deg": 3,
         "liquid_content": 0.03, "bridges_per_grain": 6}},)";
  return R"({"name": "wet validation", "grains": {"count": )" + std::to_string(count) +
         R"(, "diameter_m": 0.0005, "polydispersity": 0.05, "density_kg_m3": 1050},
         "material": {"young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": 0.09,
                      "restitution": 0.5, "stiffness_level": 1e4},)" +
         (wet ? capillary : std::string()) + R"("shear": {)" + shear + R"(}, "run": {"strain": )" +
         std::to_string(strain) + R"(, "seed": 11, "sample_every_strain": 0.02}})";
}

Summary run(const std::string& json, const char* label) {
  meniscus::runner::RunOptions options;
  options.threads = validation_threads();
  const auto result =
      meniscus::runner::run_scene(meniscus::scene::parse_scene_json(json, label), options);
  const Summary& s = result.summary;
  std::cout << label << ": mu_eff " << s.mu_eff() << " +- " << s.mu_eff_err() << ", phi "
            << s.solid_fraction() << " +- " << s.solid_fraction_err() << ", Z " << s.coordination()
            << ", bridges/grain " << s.bridges_per_particle() << ", sigma_yy/sigma_n "
            << s.measured_normal_stress_pa() / s.normal_stress_pa() << ", steady from strain "
            << s.steady_from_strain() << ", wall " << s.wall_s() << " s\n";
  EXPECT_EQ(s.status(), "ok");
  return s;
}

}  // namespace

// Paper's central trend at I = 0.05: as P* goes 10, 2, 1, 0.5, mu_eff increases and phi decreases.
// Monotonicity is asserted beyond one combined standard error between neighbours.
TEST(WetValidation, FrictionRisesAndPackingLoosensAsReducedPressureFalls) {
  const double reduced[] = {10, 2, 1, 0.5};
  Summary previous;
  bool first = true;
  for (double p : reduced) {
    const std::string label = "P* = " + std::to_string(p);
    const Summary s = run(
        (scene(R"("inertial_number": 0.05, "reduced_pressure": )" + std::to_string(p), true, 5.0)),
        label.c_str());
    if (!first) {
      const double mu_err = std::hypot(s.mu_eff_err(), previous.mu_eff_err());
      const double phi_err = std::hypot(s.solid_fraction_err(), previous.solid_fraction_err());
      EXPECT_GT(s.mu_eff() - previous.mu_eff(), mu_err) << label;
      EXPECT_LT(s.solid_fraction() - previous.solid_fraction(), -phi_err) << label;
    }
    previous = s;
    first = false;
  }
}

// P* = 1e3: capillary forces are a thousandth of the confining force; mu_eff and phi must equal
// the dry ones at the same sigma_n within 3 combined standard errors.
TEST(WetValidation, LargeReducedPressureReproducesTheDryState) {
  const double f0 = M_PI * 0.0005 * 0.0206 * std::cos(3 * M_PI / 180);
  const double sigma = 1000 * f0 / (0.0005 * 0.0005);
  const Summary wet =
      run((scene(R"("inertial_number": 0.05, "reduced_pressure": 1000)", true, 5.0)), "P* = 1000");
  const Summary dry =
      run((scene(R"("inertial_number": 0.05, "normal_stress_pa": )" + std::to_string(sigma), false,
                 5.0)),
          "dry, same sigma_n");
  EXPECT_NEAR(wet.mu_eff(), dry.mu_eff(), 3 * std::hypot(wet.mu_eff_err(), dry.mu_eff_err()));
  EXPECT_NEAR(wet.solid_fraction(), dry.solid_fraction(),
              3 * std::hypot(wet.solid_fraction_err(), dry.solid_fraction_err()));
}

// Quasistatic limit (I = 0.005): wet grains at P* = 1 pack looser than dry ones (paper: phi_0
// falls from 0.615 to 0.605 as P* decreases).
TEST(WetValidation, WetQuasistaticPackingIsLooserThanDry) {
  const Summary wet = run((scene(R"("inertial_number": 0.005, "reduced_pressure": 1)", true, 2.5)),
                          "quasistatic wet P* = 1");
  const Summary dry =
      run((scene(R"("inertial_number": 0.005, "normal_stress_pa": 129.4)", false, 2.5)),
          "quasistatic dry");
  EXPECT_LT(wet.solid_fraction() + std::hypot(wet.solid_fraction_err(), dry.solid_fraction_err()),
            dry.solid_fraction());
}
