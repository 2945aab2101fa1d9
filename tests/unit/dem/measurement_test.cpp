// The measurements of physics.md section 5 on hand-built states where they are known exactly:
// sigma = (1/V) [sum_pairs f_ij (x) r_ij + sum_i m_i u_i (x) u_i] (compressive positive),
// phi = sum V_grain / V_cell, Z = 2 contacts / N, kinetic energy of the fluctuations.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_support.hpp"

namespace meniscus::dem {
namespace {

using testing::FixedBoxMaterial;

constexpr double kD = 1e-3;
constexpr double kSide = 10 * kD;

ShearBox cube() {
  ShearBox box;
  box.length = Vec3(kSide, kSide, kSide);
  return box;
}

Particles grains_at(const std::vector<Vec3>& positions, double radius, double mass) {
  Particles p;
  p.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    p.position[i] = positions[i];
    p.radius[i] = radius;
    p.mass[i] = mass;
    p.id[i] = static_cast<std::uint32_t>(i);
  }
  return p;
}

TEST(Measurement, ContactStressOfOnePairIsForceTimesBranchOverVolume) {
  FixedBoxMaterial mat;  // E = 1e7 Pa, nu = 0.3, frictionless, undamped
  const double radius = 0.5 * kD;
  const double mass = testing::sphere_mass(radius, mat.density_kg_m3);
  const double overlap = 2e-6;
  const Vec3 n = Vec3(1, 1, 0.5).normalized();  // from grain 1 to grain 0
  const Vec3 centre(0.5 * kSide, 0.5 * kSide, 0.5 * kSide);
  const Particles p = grains_at(
      {centre + 0.5 * (kD - overlap) * n, centre - 0.5 * (kD - overlap) * n}, radius, mass);
  // A step so short that the overlap does not change: dt = 1e-10 s.
  auto engine =
      testing::make_fixed_engine(testing::fixed_box_params(2, mat, 1e-10, 0.1 * kD), p, cube());
  engine->advance(1);
  const Measurement m = engine->measure();
  const double e_star = mat.young_modulus_pa / (2 * (1 - mat.poisson_ratio * mat.poisson_ratio));
  const double f_h = 4.0 / 3.0 * e_star * std::sqrt(0.5 * radius) * std::pow(overlap, 1.5);
  const double volume = kSide * kSide * kSide;
  // f on 0 = F_H n, r_01 = (d - delta) n: sigma = F_H (d - delta) n (x) n / V, compressive > 0.
  // The engine accumulates the diagonal and upper triangle (a <= b) only (types.hpp).
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const double expected = f_h * (kD - overlap) * n[a] * n[b] / volume;
      EXPECT_NEAR(m.stress_pa(a, b), expected, 1e-6 * f_h * kD / volume) << a << b;
    }
  }
  EXPECT_EQ(m.steps_averaged, 1u);
  EXPECT_NEAR(m.solid_fraction, 2 * (4.0 / 3.0) * kPi * std::pow(radius, 3) / volume, 1e-15);
  EXPECT_DOUBLE_EQ(m.coordination, 1.0);  // 2 * 1 contact / 2 grains
  EXPECT_NEAR(m.max_overlap_over_d, overlap / kD, 1e-6 * overlap / kD);
  EXPECT_NEAR(m.mu_eff, -m.stress_pa(0, 1) / m.stress_pa(1, 1), 1e-15);
}

// measure() on a freshly made engine (no step yet, nothing averaged) reports "the state after
// the last step" (engine.hpp): the same stress, in Pa, as after one step too short to move.
TEST(Measurement, StressBeforeTheFirstStepIsInPascalToo) {
  FixedBoxMaterial mat;
  const double radius = 0.5 * kD;
  const double mass = testing::sphere_mass(radius, mat.density_kg_m3);
  const double overlap = 2e-6;
  const Vec3 n = Vec3(1, 1, 0.5).normalized();
  const Vec3 centre(0.5 * kSide, 0.5 * kSide, 0.5 * kSide);
  const Particles p = grains_at(
      {centre + 0.5 * (kD - overlap) * n, centre - 0.5 * (kD - overlap) * n}, radius, mass);
  auto engine =
      testing::make_fixed_engine(testing::fixed_box_params(2, mat, 1e-10, 0.1 * kD), p, cube());
  const Measurement before = engine->measure();
  engine->advance(1);
  const Measurement after = engine->measure();
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b)
      EXPECT_NEAR(before.stress_pa(a, b), after.stress_pa(a, b), 1e-6 * after.stress_pa(1, 1))
          << "component " << a << b << " (ratio " << before.stress_pa(a, b) / after.stress_pa(a, b)
          << ")";
}

TEST(Measurement, KineticStressAndEnergyOfFreeGrains) {
  FixedBoxMaterial mat;
  const double radius = 0.5 * kD;
  const double mass = testing::sphere_mass(radius, mat.density_kg_m3);
  Particles p = grains_at(
      {Vec3(2 * kD, 2 * kD, 2 * kD), Vec3(6 * kD, 6 * kD, 6 * kD), Vec3(2 * kD, 7 * kD, 4 * kD)},
      radius, mass);
  p.velocity = {Vec3(0.1, -0.2, 0.05), Vec3(-0.3, 0.0, 0.1), Vec3(0.0, 0.25, -0.15)};
  p.angular_velocity = {Vec3(10, 0, 0), Vec3(0, -5, 3), Vec3::Zero()};
  auto engine =
      testing::make_fixed_engine(testing::fixed_box_params(3, mat, 1e-7, 0.1 * kD), p, cube());
  engine->advance(10);  // free flight: velocities unchanged, no contact
  const Measurement m = engine->measure();
  const double volume = kSide * kSide * kSide;
  double kinetic = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    kinetic += 0.5 * mass * p.velocity[i].squaredNorm() +
               0.5 * 0.4 * mass * radius * radius * p.angular_velocity[i].squaredNorm();
  }
  // The engine accumulates the diagonal and upper triangle (a <= b) only (types.hpp).
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      double expected = 0;
      for (std::size_t i = 0; i < 3; ++i) expected += mass * p.velocity[i][a] * p.velocity[i][b];
      expected /= volume;
      EXPECT_NEAR(m.stress_pa(a, b), expected, 1e-12 * mass * 0.1 / volume) << a << b;
    }
  }
  EXPECT_NEAR(m.kinetic_energy_j, kinetic, 1e-12 * kinetic);
  EXPECT_EQ(m.coordination, 0.0);
  EXPECT_EQ(m.steps_averaged, 10u);
}

TEST(Measurement, CoordinationCountsContactsOncePerPair) {
  // A straight chain of 4 touching grains and one loose grain: 3 contacts, Z = 2 * 3 / 5.
  FixedBoxMaterial mat;
  const double radius = 0.5 * kD;
  const double mass = testing::sphere_mass(radius, mat.density_kg_m3);
  const double step = kD - 1e-7;
  std::vector<Vec3> r;
  for (int k = 0; k < 4; ++k) r.push_back(Vec3(2 * kD + k * step, 5 * kD, 5 * kD));
  r.push_back(Vec3(5 * kD, 1.5 * kD, 8 * kD));
  auto engine = testing::make_fixed_engine(testing::fixed_box_params(5, mat, 1e-10, 0.1 * kD),
                                           grains_at(r, radius, mass), cube());
  engine->advance(1);
  EXPECT_DOUBLE_EQ(engine->measure().coordination, 2.0 * 3 / 5);
}

}  // namespace
}  // namespace meniscus::dem
