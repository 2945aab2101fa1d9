// Two-grain head-on Hertz collision through the whole engine (integrator + pair law), against
// the analytic Hertz results (physics.md sections 2 and 8).
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "dem_test_support.hpp"
#include "meniscus/dem/restitution.hpp"

namespace meniscus::dem {
namespace {

using testing::FixedBoxMaterial;

struct Collision {
  double duration_s = 0;
  double restitution = 0;
  double analytic_duration_s = 0;  // 2.868 (m*^2 / (E*^2 R* v))^(1/5)
  double exact_duration_s = 0;     // the same with the exact prefactor
};

// Hertz, F = K delta^(3/2) with K = (4/3) E* sqrt(R*): the undamped contact lasts
//   t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) delta_max / v,
//   delta_max = (5 m* v^2 / (4 K))^(2/5),
// i.e. t_c = c (m*^2 / (E*^2 R* v))^(1/5) with c = (4/5) B(2/5, 1/2) (15/16)^(2/5) = 2.8683
// (Johnson, Contact Mechanics, 1985, sec. 11.4; physics.md section 8 rounds c to 2.868).
double exact_prefactor() {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 0.8 * beta * std::pow(15.0 / 16.0, 0.4);
}

// Two grains (radii R and ratio * R) approaching head-on along x at relative speed v in a big
// fixed box; the step is t_c / steps_per_contact. Contact start and end are interpolated
// linearly between steps.
Collision collide(double v, double damping_ratio, double steps_per_contact = 20000,
                  double ratio = 1.0) {
  FixedBoxMaterial mat;
  mat.diameter_m = 1e-3;
  mat.density_kg_m3 = 2500;
  mat.young_modulus_pa = 7e7;
  mat.poisson_ratio = 0.3;
  mat.damping_ratio = damping_ratio;
  const double radii[2] = {0.5 * mat.diameter_m, 0.5 * mat.diameter_m * ratio};
  const double masses[2] = {testing::sphere_mass(radii[0], mat.density_kg_m3),
                            testing::sphere_mass(radii[1], mat.density_kg_m3)};
  // physics.md section 2: R* = R_i R_j / (R_i + R_j), m* = m_i m_j / (m_i + m_j).
  const double m_star = masses[0] * masses[1] / (masses[0] + masses[1]);
  const double r_star = radii[0] * radii[1] / (radii[0] + radii[1]);
  const double e_star = mat.young_modulus_pa / (2 * (1 - mat.poisson_ratio * mat.poisson_ratio));
  const double contact = radii[0] + radii[1];

  Collision out;
  const double scale = std::pow(m_star * m_star / (e_star * e_star * r_star * v), 0.2);
  out.analytic_duration_s = 2.868 * scale;
  out.exact_duration_s = exact_prefactor() * scale;
  const double dt = out.exact_duration_s / steps_per_contact;

  const double side = 12 * mat.diameter_m;
  ShearBox box;
  box.length = Vec3(side, side, side);
  const double gap = 0.05 * out.exact_duration_s * v;  // contact after ~t_c / 20
  Particles grains;
  grains.resize(2);
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? -1.0 : 1.0;
    grains.position[k] = Vec3(0.5 * side + sign * (radii[k] + 0.5 * gap), 0.5 * side, 0.5 * side);
    grains.velocity[k] = Vec3(-sign * 0.5 * v, 0, 0);
    grains.radius[k] = radii[k];
    grains.mass[k] = masses[k];
    grains.id[k] = k;
  }
  auto params = testing::fixed_box_params(2, mat, dt, 0.1 * mat.diameter_m);
  params.grains.diameter_m = contact;  // the mean diameter
  auto engine = testing::make_fixed_engine(params, grains, box);

  auto gap_and_speed = [&](double& h, double& separating_speed) {
    const Particles& p = engine->particles();
    const std::size_t a = testing::index_of_id(p, 0), b = testing::index_of_id(p, 1);
    // d = r_b - r_a points from a to b; the separation speed is (u_b - u_a) . n.
    const Vec3 d = engine->box().minimum_image(p.position[b] - p.position[a]);
    h = d.norm() - contact;
    separating_speed = (p.velocity[b] - p.velocity[a]).dot(d.normalized());
  };

  double h_prev = 0, speed = 0;
  gap_and_speed(h_prev, speed);
  double t_start = -1, t_end = -1;
  const std::uint64_t max_steps = static_cast<std::uint64_t>(3 * steps_per_contact);
  for (std::uint64_t s = 0; s < max_steps; ++s) {
    const double t_prev = engine->clock().time_s;
    engine->advance(1);
    double h = 0;
    gap_and_speed(h, speed);
    if (t_start < 0 && h < 0) t_start = t_prev + dt * h_prev / (h_prev - h);
    if (t_start >= 0 && h >= 0) {
      t_end = t_prev + dt * h_prev / (h_prev - h);
      break;
    }
    h_prev = h;
  }
  EXPECT_GE(t_start, 0) << "the grains never touched";
  EXPECT_GE(t_end, 0) << "the grains never separated";
  engine->advance(2);  // free flight: the velocities no longer change
  gap_and_speed(h_prev, speed);
  out.duration_s = t_end - t_start;
  out.restitution = speed / v;
  return out;
}

// Undamped: duration against the analytic Hertz value (physics.md section 8, tolerance 1e-3
// relative, the requirement); against the exact prefactor the step t_c / 20000 allows
// far less (measured: ~1e-9), so that is checked to 1e-6.
TEST(HertzCollision, UndampedContactDurationMatchesHertz) {
  for (double v : {0.05, 0.5}) {
    const Collision c = collide(v, 0.0);
    std::cout << std::setprecision(9) << "v = " << v << " m/s: t_c = " << c.duration_s
              << " s, 2.868 (...)^(1/5) = " << c.analytic_duration_s
              << " s, exact = " << c.exact_duration_s << " s, rel. dev. "
              << c.duration_s / c.exact_duration_s - 1 << "\n";
    EXPECT_NEAR(c.duration_s / c.analytic_duration_s, 1.0, 1e-3) << "v = " << v;
    EXPECT_NEAR(c.duration_s / c.exact_duration_s, 1.0, 1e-6) << "v = " << v;
    // Velocity Verlet without damping: the collision is elastic to the integrator's error.
    EXPECT_NEAR(c.restitution, 1.0, 1e-6) << "v = " << v;
  }
}

// Unequal grains (radii 0.5 mm and 0.3 mm, masses 4.6 : 1): the same law with R* and m* of the
// pair; momentum is exchanged so that the relative velocity reverses with e.
TEST(HertzCollision, UnequalGrainsUseEffectiveRadiusAndMass) {
  for (double zeta : {0.0, hertz_damping_ratio(0.7)}) {
    const Collision c = collide(0.2, zeta, 20000, 0.6);
    if (zeta == 0) {
      EXPECT_NEAR(c.duration_s / c.analytic_duration_s, 1.0, 1e-3);
      EXPECT_NEAR(c.duration_s / c.exact_duration_s, 1.0, 1e-6);
      EXPECT_NEAR(c.restitution, 1.0, 1e-6);
    } else {
      EXPECT_NEAR(c.restitution, 0.7, 1e-3);
    }
  }
}

// Damped: restitution equals the requested e when zeta = hertz_damping_ratio(e) (physics.md
// section 2, the Hertz conversion); tolerance 1e-3 (issue 2).
TEST(HertzCollision, RestitutionMatchesRequested) {
  for (double e : {0.5, 0.9}) {
    const double zeta = hertz_damping_ratio(e);
    const Collision c = collide(0.3, zeta);
    std::cout << std::setprecision(9) << "e requested " << e << " (zeta = " << zeta
              << "): measured " << c.restitution << "\n";
    EXPECT_NEAR(c.restitution, e, 1e-3) << "e = " << e;
  }
}

// With k_n ~ delta^(1/2) and F_D = -2 zeta sqrt(m* k_n) v_n the equation of motion scales out
// the impact velocity, so e does not depend on it (the Hertz property that motivates this
// damping form: Tsuji, Tanaka & Ishida 1992). Three impact speeds over two decades.
TEST(HertzCollision, RestitutionIndependentOfImpactVelocity) {
  for (double e : {0.5, 0.9}) {
    const double zeta = hertz_damping_ratio(e);
    double lo = 1e300, hi = -1e300;
    for (double v : {0.01, 0.1, 1.0}) {
      const Collision c = collide(v, zeta);
      std::cout << std::setprecision(9) << "e requested " << e << ", v = " << v << " m/s: measured "
                << c.restitution << "\n";
      EXPECT_NEAR(c.restitution, e, 1e-3) << "e = " << e << ", v = " << v;
      lo = std::min(lo, c.restitution);
      hi = std::max(hi, c.restitution);
    }
    EXPECT_LT(hi - lo, 1e-4) << "e = " << e << " varies with the impact velocity";
  }
}

// The conversion itself: hertz_restitution(hertz_damping_ratio(e)) = e (round trip), and e
// decreases with zeta.
TEST(HertzCollision, DampingRatioConversionRoundTrips) {
  EXPECT_EQ(hertz_damping_ratio(1.0), 0.0);
  EXPECT_EQ(hertz_restitution(0.0), 1.0);
  double previous = 1.0;
  for (double e : {0.99, 0.9, 0.7, 0.5, 0.3, 0.1}) {
    const double zeta = hertz_damping_ratio(e);
    EXPECT_NEAR(hertz_restitution(zeta), e, 1e-9) << "e = " << e;
    EXPECT_GT(zeta, 0);
    EXPECT_LT(hertz_restitution(zeta), previous);
    previous = hertz_restitution(zeta);
  }
}

}  // namespace
}  // namespace meniscus::dem
