// Control numbers of physics.md section 1, on hand-computed values and the spec's own example.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/rheology/control_numbers.hpp"

namespace meniscus::rheology {
namespace {

constexpr double kGrainDiameter_m = 0.5e-3;
constexpr double kSiliconeOilTension_n_m = 20.6e-3;

TEST(ControlNumbers, CapillaryForceMaxIsPiDGammaCosTheta) {
  // pi * 0.5e-3 * 20.6e-3 = 3.2358404331974875e-5 N
  EXPECT_NEAR(capillary_force_max(kGrainDiameter_m, kSiliconeOilTension_n_m), 3.2358404331974875e-5,
              1e-12 * 3.24e-5);
  // cos(pi/3) = 1/2.
  EXPECT_NEAR(capillary_force_max(kGrainDiameter_m, kSiliconeOilTension_n_m, kPi / 3),
              0.5 * 3.2358404331974875e-5, 1e-12 * 3.24e-5);
}

TEST(ControlNumbers, PairCapillaryForceMaxIsTwoPiRGammaCosTheta) {
  // F0 = 2 pi R Gamma cos(theta), R = 2 R*, for grains of radii a and b (physics.md section 3).
  const double theta = 3.0 * kPi / 180.0;
  auto f0_formula = [&](double a, double b) {
    const double radius = 2 * a * b / (a + b);
    return 2 * kPi * radius * kSiliconeOilTension_n_m * std::cos(theta);
  };
  const double gamma_cos = kSiliconeOilTension_n_m * std::cos(theta);
  // Equal grains: the control number pi d Gamma cos(theta).
  const double r = 0.5 * kGrainDiameter_m;
  EXPECT_NEAR(formulas::pair_capillary_force_max(gamma_cos, r / 2),
              capillary_force_max(kGrainDiameter_m, kSiliconeOilTension_n_m, theta),
              1e-12 * f0_formula(r, r));
  EXPECT_NEAR(formulas::pair_capillary_force_max(gamma_cos, 0.12e-3), f0_formula(0.3e-3, 0.2e-3),
              1e-12 * f0_formula(0.3e-3, 0.2e-3));
}

TEST(ControlNumbers, ReducedPressureIsOneAt129Pa) {
  // physics.md: silicone oil (20.6 mN/m), d = 0.5 mm, theta = 0: P* = 1 at sigma_n = 129.4 Pa
  // (quoted to four digits: the exact value is F0 / d^2 = 129.4336 Pa).
  const double f0_n = capillary_force_max(kGrainDiameter_m, kSiliconeOilTension_n_m);
  EXPECT_NEAR(reduced_pressure(129.4, kGrainDiameter_m, f0_n), 1.0, 5e-4);
  EXPECT_NEAR(normal_stress_from_reduced_pressure(1.0, kGrainDiameter_m, f0_n), 129.4, 0.05);
  EXPECT_NEAR(normal_stress_from_reduced_pressure(1.0, kGrainDiameter_m, f0_n), 129.4336173278995,
              1e-12 * 129.4);
}

TEST(ControlNumbers, InertialNumberHandComputed) {
  // 10 1/s * 0.5e-3 m / sqrt(100 Pa / 1050 kg/m^3) = 5e-3 / 0.30861 = 0.016201851746019652
  EXPECT_NEAR(inertial_number(10.0, kGrainDiameter_m, 100.0, 1050.0), 0.016201851746019652,
              1e-12 * 0.0162);
}

TEST(ControlNumbers, InversesRoundTrip) {
  const double f0_n = capillary_force_max(kGrainDiameter_m, kSiliconeOilTension_n_m);
  for (double sigma_pa : {10.0, 129.4, 625.7, 1e4}) {
    const double p_star = reduced_pressure(sigma_pa, kGrainDiameter_m, f0_n);
    EXPECT_NEAR(normal_stress_from_reduced_pressure(p_star, kGrainDiameter_m, f0_n), sigma_pa,
                1e-13 * sigma_pa);
    for (double rate_per_s : {1e-3, 0.176, 150.0}) {
      const double i = inertial_number(rate_per_s, kGrainDiameter_m, sigma_pa, 1050.0);
      EXPECT_NEAR(shear_rate_from_inertial_number(i, kGrainDiameter_m, sigma_pa, 1050.0),
                  rate_per_s, 1e-13 * rate_per_s);
    }
  }
}

TEST(ControlNumbers, StiffnessLevelOfPolystyreneNearOneHundredThousand) {
  // E = 3.4 GPa, nu = 0.34, sigma_n = 100 Pa: (3.4e9 / (1 - 0.1156) / 100)^(2/3) = 1.139e5,
  // physics.md: "real polystyrene beads at ~100 Pa: kappa ~ 1e5".
  EXPECT_NEAR(stiffness_level(3.4e9, 0.34, 100.0), 113907.7977414186, 1e-10 * 1.14e5);
}

TEST(ControlNumbers, YoungModulusFromStiffnessLevelInvertsIt) {
  // sigma_n kappa^(3/2) (1 - nu^2) = 100 Pa 1e6 (1 - 0.1225) = 8.775e7 Pa.
  EXPECT_NEAR(formulas::young_modulus_from_stiffness_level(1e4, 0.35, 100.0), 8.775e7,
              1e-12 * 8.775e7);
  for (double kappa : {10.0, 1e4, 1.14e5})
    EXPECT_NEAR(stiffness_level(formulas::young_modulus_from_stiffness_level(kappa, 0.35, 129.4),
                                0.35, 129.4),
                kappa, 1e-12 * kappa);
}

TEST(ControlNumbers, BridgeVolumeSharesAGrainsLiquidAmongItsBridges) {
  // physics.md section 3: V = 2 epsilon (pi d^3 / 6) / z; eps = 0.03, z = 6, d = 0.5 mm.
  EXPECT_NEAR(formulas::bridge_volume(0.03, kGrainDiameter_m, 6.0), 6.544984694978737e-13,
              1e-12 * 6.54e-13);
}

TEST(ControlNumbers, RejectsNonPhysicalArguments) {
  EXPECT_THROW(inertial_number(1.0, 0.0, 100.0, 1050.0), InputError);
  EXPECT_THROW(inertial_number(1.0, 5e-4, -1.0, 1050.0), InputError);
  EXPECT_THROW(capillary_force_max(5e-4, 0.02, kPi / 2), InputError);
  EXPECT_THROW(reduced_pressure(100.0, 5e-4, 0.0), InputError);
  EXPECT_THROW(normal_stress_from_reduced_pressure(-1.0, 5e-4, 3e-5), InputError);
  EXPECT_THROW(stiffness_level(3.4e9, 0.6, 100.0), InputError);
  try {
    shear_rate_from_inertial_number(1e-3, 5e-4, 100.0, NAN);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "grain_density_kg_m3");
  }
}

}  // namespace
}  // namespace meniscus::rheology
