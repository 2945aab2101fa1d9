// Reproduces the synthetic truth shipped with the project,
// shared/examples/rheometer/annular-ps500-eps0.03.truth.json (values copied below verbatim):
// each step's torque, rotation and gap, with the cell, the sample and F_n = 2.96 N, must give
// the file's stress, shear rate, solid fraction, I, P* and mu_eff to 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/rheology/rheometer_reading.hpp"

namespace meniscus::rheology {
namespace {

struct TruthStep {
  double rotation_rpm, torque_nm, gap_m;
  double shear_stress_pa, sigma_n_pa, shear_rate_per_s, solid_fraction, inertial_number,
      reduced_pressure, mu_eff;
};

// clang-format off
constexpr TruthStep kSteps[] = {
  {0.5, 0.030548923947698224, 0.009801813999825323, 178.17400514565193, 625.6731476295556, 0.1762812434009846, 0.6111439706216432, 0.00011418183041224129, 4.833930786655774, 0.2847716988026215},
  {1.5, 0.030760020425991328, 0.00980272960796692, 179.40520743199167, 625.6731476295556, 0.528794334407663, 0.6110868877051936, 0.00034251349632783757, 4.833930786655774, 0.28673950306432633},
  {5.0, 0.03122312776505096, 0.009805934236464656, 182.10624166658104, 625.6731476295556, 1.7620717392220033, 0.6108871814449119, 0.0011413385373303195, 4.833930786655774, 0.2910565082687571},
  {15.0, 0.032062429164519984, 0.009815090317885964, 187.00139581746936, 625.6731476295556, 5.281283931719989, 0.6103173107059386, 0.0034208214930663383, 4.833930786655774, 0.2988803283726472},
  {50.0, 0.033898401531611576, 0.009847136602857397, 197.70954876392037, 625.6731476295556, 17.546988826914408, 0.6083311087011645, 0.011365629512396795, 4.833930786655774, 0.3159949400305396},
  {150.0, 0.0371969150299337, 0.009938697417064813, 216.94784868012184, 625.6731476295556, 52.15600858843769, 0.602726823825287, 0.03378276901574844, 4.833930786655774, 0.3467431030116237},
  {450.0, 0.04339621198206113, 0.010213379859682507, 253.1047217974482, 625.6731476295556, 152.25991639317024, 0.5865168640985289, 0.09862260792341278, 4.833930786655774, 0.4045318594163238},
};
// clang-format on

void expect_relative(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::abs(expected)) << what;
}

TEST(RheometerTruth, ReproducesEveryStepOfTheSyntheticRun) {
  const AnnularCell cell{0.021, 0.045};
  const GranularSample sample{.grain_mass_kg = 0.0313,
                              .grain_density_kg_m3 = 1050.0,
                              .grain_diameter_m = 0.0005,
                              .surface_tension_n_m = 0.0206,
                              .contact_angle_rad = 0.0};
  for (const TruthStep& step : kSteps) {
    SCOPED_TRACE(step.rotation_rpm);
    const RheometerReading reading{.torque_nm = step.torque_nm,
                                   .normal_force_n = 2.96,
                                   .gap_m = step.gap_m,
                                   .angular_velocity_rad_s = rpm_to_rad_per_s(step.rotation_rpm),
                                   .angle_rad = 0.0};
    const DerivedReading derived = derive_reading(cell, sample, reading);
    expect_relative(derived.shear_stress_pa, step.shear_stress_pa, "shear_stress_pa");
    expect_relative(derived.normal_stress_pa, step.sigma_n_pa, "sigma_n_pa");
    expect_relative(derived.shear_rate_per_s, step.shear_rate_per_s, "shear_rate_per_s");
    expect_relative(derived.solid_fraction, step.solid_fraction, "solid_fraction");
    expect_relative(derived.inertial_number, step.inertial_number, "inertial_number");
    expect_relative(derived.mu_eff, step.mu_eff, "mu_eff");
    ASSERT_TRUE(derived.reduced_pressure.has_value());
    expect_relative(*derived.reduced_pressure, step.reduced_pressure, "reduced_pressure");
  }
}

TEST(RheometerTruth, DrySampleHasNoReducedPressure) {
  const GranularSample dry{.grain_mass_kg = 0.0313,
                           .grain_density_kg_m3 = 1050.0,
                           .grain_diameter_m = 0.0005,
                           .surface_tension_n_m = 0.0,
                           .contact_angle_rad = 0.0};
  const RheometerReading reading{.torque_nm = 0.03,
                                 .normal_force_n = 2.96,
                                 .gap_m = 0.0098,
                                 .angular_velocity_rad_s = 1.0,
                                 .angle_rad = 3.0};
  const DerivedReading derived = derive_reading(AnnularCell{0.021, 0.045}, dry, reading);
  EXPECT_FALSE(derived.reduced_pressure.has_value());
  // Eq. 7: 3 rad * 0.066 m / (2 * 0.0098 m).
  EXPECT_NEAR(derived.shear_strain, 3.0 * 0.066 / 0.0196, 1e-12 * 10.1);
}

}  // namespace
}  // namespace meniscus::rheology
