// Dry sheared granular flow against the literature (physics.md sections 5 and 8, issue 2):
// frictionless spheres in quasistatic shear (Peyneau & Roux 2008), the trend of mu_eff and phi with
// the inertial number, and the accuracy of the normal-stress control. The numbers are printed so
// that they can be copied into docs/validation.md. The cheap runs come first, the long
// frictionless ones (~1e7 steps of 1000 grains in all) last.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "meniscus/rheology/fits.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

// 2 threads by default; MENISCUS_VALIDATION_THREADS overrides it (the results do not depend on
// it: the engine sums forces in a fixed order, see dem_tests EngineDeterminism; on a loaded
// machine one thread avoids the barrier stalls of an oversubscribed OpenMP team).
int threads() {
  const char* env = std::getenv("MENISCUS_VALIDATION_THREADS");
  return env ? std::max(1, std::atoi(env)) : 2;
}
const int kThreads = threads();

v1::Scene example(const std::string& name) {
  return scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/" + name);
}

v1::Summary run(const v1::Scene& scene, const std::string& label) {
  runner::RunOptions options;
  options.threads = kThreads;
  const auto t0 = std::chrono::steady_clock::now();
  const runner::RunResult result = runner::run_scene(scene, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const v1::Summary& s = result.summary;
  std::cout << std::setprecision(5) << "| " << label << " | N = " << s.particles()
            << " | I = " << s.inertial_number() << " | strain " << s.strain()
            << " | mu_eff = " << s.mu_eff() << " +- " << s.mu_eff_err() << " (std "
            << s.mu_eff_std() << ") | phi = " << s.solid_fraction() << " +- "
            << s.solid_fraction_err() << " (std " << s.solid_fraction_std()
            << ") | sigma_yy / sigma_n = " << s.measured_normal_stress_pa() / s.normal_stress_pa()
            << " | Z = " << s.coordination() << " | steady from strain " << s.steady_from_strain()
            << (s.steady_state_found() ? "" : " (no steady window found)")
            << " | max overlap / d = " << s.max_overlap_over_d() << " | kappa = " << s.kappa()
            << " | " << s.steps() << " steps, " << wall << " s wall on " << kThreads << " threads |"
            << std::endl;
  EXPECT_EQ(s.status(), "ok") << label;
  return s;
}

// physics.md section 5: steady-state mean sigma_yy within 1 % of the imposed sigma_n.
void expect_pressure_held(const v1::Summary& s, const std::string& label) {
  EXPECT_NEAR(s.measured_normal_stress_pa() / s.normal_stress_pa(), 1.0, 0.01) << label;
}

// mu(I) rises and phi(I) falls with the inertial number (GDR MiDi 2004; da Cruz et al. 2005;
// physics.md section 8, the seed paper's dry curve) for friction 0.09 (polystyrene).
// dry-quick.json with I overridden, 500 grains, strain 3.5.
TEST(DryRheologyValidation, MuRisesAndPhiFallsWithInertialNumber) {
  const std::vector<double> numbers = {0.01, 0.0316, 0.1};
  std::vector<v1::Summary> results;
  for (double inertial : numbers) {
    v1::Scene scene = example("dry-quick.json");
    scene.mutable_shear()->set_inertial_number(inertial);
    scene.mutable_run()->set_strain(3.5);
    results.push_back(run(scene, "friction 0.09, I = " + std::to_string(inertial)));
    expect_pressure_held(results.back(), "I = " + std::to_string(inertial));
  }
  for (std::size_t k = 1; k < results.size(); ++k) {
    EXPECT_GT(results[k].mu_eff(), results[k - 1].mu_eff())
        << "I " << numbers[k - 1] << " -> " << numbers[k];
    EXPECT_LT(results[k].solid_fraction(), results[k - 1].solid_fraction())
        << "I " << numbers[k - 1] << " -> " << numbers[k];
  }
  // Over the decade the change is well outside the statistical error (3 combined standard errors).
  const v1::Summary& lo = results.front();
  const v1::Summary& hi = results.back();
  EXPECT_GT(hi.mu_eff() - lo.mu_eff(), 3 * std::hypot(hi.mu_eff_err(), lo.mu_eff_err()));
  EXPECT_GT(lo.solid_fraction() - hi.solid_fraction(),
            3 * std::hypot(hi.solid_fraction_err(), lo.solid_fraction_err()));
}

// The cell height control (physics.md section 5): dry-quick.json as shipped (I = 0.05,
// sigma_n = 129.4 Pa, strain 3).
TEST(DryRheologyValidation, PressureControlHoldsTheMeanNormalStress) {
  const v1::Summary s = run(example("dry-quick.json"), "dry-quick (pressure control)");
  expect_pressure_held(s, "dry-quick");
  std::cout << "pressure control: target " << s.normal_stress_pa() << " Pa, steady mean sigma_yy "
            << s.measured_normal_stress_pa() << " Pa, relative deviation "
            << s.measured_normal_stress_pa() / s.normal_stress_pa() - 1 << std::endl;
}

// Peyneau & Roux, PRE 78, 011307 (2008): frictionless spheres in quasistatic shear have
// mu_0 ~ 0.10 and phi ~ 0.639 as I -> 0. The bounds, mu_eff in [0.09, 0.13] and phi in
// [0.625, 0.645], are for that limit. The shipped scene runs at I = 0.003, where mu(I) has not
// reached it (mu_eff there is ~0.14 on this engine: mu rises like c I^alpha, alpha ~ 0.4, from
// its limit, as in the paper). So the scene is run at I = 0.001, 0.003, 0.01 and 0.03: the
// slowest run must already lie within the bounds on both mu_eff and phi, and the limit fitted
// with mu = mu_0 + c I^alpha and phi = phi_0 - c_phi I^beta (core/rheology, physics.md
// section 7) must too. The shipped scene's own phi must be in its bounds (phi converges faster).
// Long: the I = 0.001 run alone is ~2e7 steps of 1000 grains.
TEST(DryRheologyValidation, FrictionlessQuasistaticMatchesPeyneauRoux) {
  std::vector<rheology::DataPoint> friction, packing;
  for (const double inertial : {0.001, 0.003, 0.01, 0.03}) {
    v1::Scene scene = example("frictionless-quasistatic.json");
    scene.mutable_shear()->set_inertial_number(inertial);
    const v1::Summary s = run(scene, "frictionless, I = " + std::to_string(inertial));
    EXPECT_TRUE(s.steady_state_found());
    expect_pressure_held(s, "frictionless");
    friction.push_back({inertial, s.mu_eff(), s.mu_eff_err()});
    packing.push_back({inertial, s.solid_fraction(), s.solid_fraction_err()});
    if (inertial <= 0.003) {
      EXPECT_GE(s.solid_fraction(), 0.625) << "I = " << inertial;
      EXPECT_LE(s.solid_fraction(), 0.645) << "I = " << inertial;
    }
    if (inertial == 0.001) {
      EXPECT_GE(s.mu_eff(), 0.09) << "I = " << inertial;
      EXPECT_LE(s.mu_eff(), 0.13) << "I = " << inertial;
    }
  }
  const auto mu = rheology::fit_power_law_friction(friction);
  const auto phi = rheology::fit_solid_fraction(packing);
  std::cout << "frictionless I -> 0: mu_0 = " << mu.mu_0.value << " +- " << mu.mu_0.standard_error
            << " (c " << mu.coefficient.value << ", alpha " << mu.exponent.value
            << "), phi_0 = " << phi.phi_0.value << " +- " << phi.phi_0.standard_error << " (c_phi "
            << phi.coefficient.value << ", beta " << phi.exponent.value << ")" << std::endl;
  EXPECT_GE(mu.mu_0.value, 0.09);
  EXPECT_LE(mu.mu_0.value, 0.13);
  EXPECT_GE(phi.phi_0.value, 0.625);
  EXPECT_LE(phi.phi_0.value, 0.645);
}

}  // namespace
}  // namespace meniscus
