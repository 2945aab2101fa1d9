// Eq. 4-8 of physics.md section 6 on hand-computed numbers for the lab's cell
// (R_i = 21 mm, R_o = 45 mm). Expected values were computed by hand (and checked with a
// calculator) from the formulas; tolerances are rounding only (1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/rheology/annular_cell.hpp"

namespace meniscus::rheology {
namespace {

constexpr double kRelative = 1e-12;
const AnnularCell kLabCell{0.021, 0.045};

TEST(AnnularCell, AnnulusAreaIsPiTimesDifferenceOfSquares) {
  // pi (0.045^2 - 0.021^2) = pi * 1.584e-3
  EXPECT_NEAR(annulus_area_m2(kLabCell), 0.004976282763286232, 0.004976 * kRelative);
}

TEST(AnnularCell, ShearStressFromTorqueEq4) {
  // tau = 3 T / (2 pi (R_o^3 - R_i^3)), R_o^3 - R_i^3 = 8.1864e-5 m^3; T = 0.1 N m.
  EXPECT_NEAR(shear_stress_from_torque(kLabCell, 0.1), 583.2415094250051, 583.24 * kRelative);
  // Linear in T, odd in sign (reverse rotation).
  EXPECT_NEAR(shear_stress_from_torque(kLabCell, -0.2), -2 * 583.2415094250051, 1167 * kRelative);
}

TEST(AnnularCell, NormalStressEq5AddsHalfTheGrainWeight) {
  // (2.96 + 0.0313 * 9.81 / 2) / 4.976282763286232e-3
  EXPECT_NEAR(normal_stress(kLabCell, 2.96, 0.0313), 625.6731476295556, 625.67 * kRelative);
  // Without grains only the plate's force acts.
  EXPECT_NEAR(normal_stress(kLabCell, 2.96, 0.0), 2.96 / 0.004976282763286232, 595 * kRelative);
  // Another gravity is honoured.
  EXPECT_NEAR(normal_stress(kLabCell, 0.0, 2.0, 10.0), 10.0 / 0.004976282763286232,
              2009 * kRelative);
}

TEST(AnnularCell, MeanShearRateEq6) {
  // Omega (R_o + R_i) / (2 h) = 1 * 0.066 / 0.02 = 3.3 1/s.
  EXPECT_NEAR(mean_shear_rate(kLabCell, 1.0, 0.01), 3.3, 3.3 * kRelative);
}

TEST(AnnularCell, ShearStrainEq7) {
  // One turn (2 pi) over h = 10 mm: 2 pi * 3.3.
  EXPECT_NEAR(shear_strain(kLabCell, 2 * kPi, 0.01), 20.734511513692635, 20.7 * kRelative);
}

TEST(AnnularCell, SolidFractionEq8) {
  // 0.0313 / (1050 * 0.0098 * 4.976282763286232e-3)
  EXPECT_NEAR(solid_fraction(kLabCell, 0.0313, 1050.0, 0.0098), 0.6112570946069447,
              0.61 * kRelative);
}

TEST(AnnularCell, RpmConversion) {
  EXPECT_NEAR(rpm_to_rad_per_s(60.0), 2 * kPi, 1e-15);
  EXPECT_NEAR(rpm_to_rad_per_s(0.5), kPi / 60.0, 1e-15);
}

TEST(AnnularCell, RejectsBadGeometry) {
  const auto field_of = [](auto&& call) {
    try {
      call();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of([] { validate(AnnularCell{0.045, 0.021}); }), "outer_radius_m");
  EXPECT_EQ(field_of([] { validate(AnnularCell{0.03, 0.03}); }), "outer_radius_m");
  EXPECT_EQ(field_of([] { validate(AnnularCell{0.0, 0.045}); }), "inner_radius_m");
  EXPECT_EQ(field_of([] { validate(AnnularCell{-0.01, 0.045}); }), "inner_radius_m");
  EXPECT_EQ(field_of([] {
              shear_stress_from_torque(AnnularCell{0.021, NAN}, 1.0);
            }),
            "outer_radius_m");
  EXPECT_EQ(field_of([] { mean_shear_rate(kLabCell, 1.0, 0.0); }), "gap_m");
  EXPECT_EQ(field_of([] { shear_strain(kLabCell, 1.0, -1e-3); }), "gap_m");
  EXPECT_EQ(field_of([] { solid_fraction(kLabCell, 0.03, 1050.0, 0.0); }), "gap_m");
  EXPECT_EQ(field_of([] { solid_fraction(kLabCell, 0.03, 0.0, 0.01); }), "grain_density_kg_m3");
  EXPECT_EQ(field_of([] { normal_stress(kLabCell, 1.0, -0.1); }), "grain_mass_kg");
  EXPECT_EQ(field_of([] {
              shear_stress_from_torque(kLabCell, std::numeric_limits<double>::quiet_NaN());
            }),
            "torque_nm");
}

}  // namespace
}  // namespace meniscus::rheology
