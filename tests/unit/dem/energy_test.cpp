// Conservation laws of the integrator and the pair law (physics.md section 8): an undamped,
// frictionless granular gas in a fixed periodic box conserves total energy (kinetic + Hertz
// elastic) and momentum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "dem_test_support.hpp"
#include "meniscus/dem/packing.hpp"

namespace meniscus::dem {
namespace {

struct Energies {
  double kinetic = 0;
  double elastic = 0;
  int contacts = 0;
  double total() const { return kinetic + elastic; }
};

// Kinetic (translation + rotation) plus the Hertz elastic energy of every contact,
// int_0^delta F_H = (8/15) E* sqrt(R*) delta^(5/2) (physics.md section 2), all pairs by brute
// force from the positions.
Energies energies(const Engine& engine) {
  const Particles& p = engine.particles();
  const double e_star = engine.params().contact.effective_modulus();
  Energies e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
                 0.5 / p.inverse_inertia(i) * p.angular_velocity[i].squaredNorm();
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double overlap = p.radius[i] + p.radius[j] -
                             engine.box().minimum_image(p.position[i] - p.position[j]).norm();
      if (overlap <= 0) continue;
      const double r_star = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      e.elastic += 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(overlap, 2.5);
      ++e.contacts;
    }
  }
  return e;
}

Vec3 momentum(const Particles& p) {
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) total += p.mass[i] * p.velocity[i];
  return total;
}

TEST(Conservation, UndampedFrictionlessGasConservesEnergyAndMomentum) {
  // 100 grains, d = 1 mm +- 10 %, phi = 0.3, no overlap at t=0.
  const GrainParams spec = testing::millimetre_grains(100);
  Packing packing = random_packing(spec, 0.3, 11);

  // Random velocities, rms 0.1 m/s, zero total momentum; no spin.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 0.1);
  Vec3 mean = Vec3::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < packing.grains.size(); ++i) {
    packing.grains.velocity[i] = Vec3(normal(rng), normal(rng), normal(rng));
    mean += packing.grains.mass[i] * packing.grains.velocity[i];
    mass += packing.grains.mass[i];
  }
  mean /= mass;
  for (auto& u : packing.grains.velocity) u -= mean;

  // E = 1e7 Pa: at 0.14 m/s (relative) a contact peaks at ~0.5 % of d and lasts t_c ~ 1e-4 s;
  // dt = t_c / 100.
  testing::FixedBoxMaterial mat;
  mat.diameter_m = spec.diameter_m;
  mat.density_kg_m3 = spec.density_kg_m3;
  mat.young_modulus_pa = 1e7;
  mat.poisson_ratio = 0.3;
  mat.friction = 0;
  mat.damping_ratio = 0;
  const double dt = 1e-6;
  auto params = testing::fixed_box_params(spec.count, mat, dt, 0.1 * spec.diameter_m);
  params.grains.polydispersity = spec.polydispersity;
  auto engine = testing::make_fixed_engine(params, packing.grains, packing.box);

  const Energies start = energies(*engine);
  const Vec3 p0 = momentum(engine->particles());
  double momentum_scale = 0;  // sum m |u|
  for (std::size_t i = 0; i < engine->particles().size(); ++i)
    momentum_scale += engine->particles().mass[i] * engine->particles().velocity[i].norm();
  ASSERT_EQ(start.contacts, 0);

  double worst = 0, worst_momentum = 0, max_elastic_share = 0;
  int contact_samples = 0;
  const int blocks = 100, steps_per_block = 1000;  // 1e5 steps in all
  for (int b = 0; b < blocks; ++b) {
    engine->advance(steps_per_block);
    const Energies now = energies(*engine);
    worst = std::max(worst, std::abs(now.total() / start.total() - 1));
    worst_momentum = std::max(worst_momentum, (momentum(engine->particles()) - p0).norm());
    max_elastic_share = std::max(max_elastic_share, now.elastic / now.total());
    contact_samples += now.contacts;
  }
  std::cout << "energy: worst relative drift " << worst << " over " << blocks * steps_per_block
            << " steps; largest elastic share " << max_elastic_share << "; contacts seen in "
            << "samples " << contact_samples << "; momentum drift " << worst_momentum << " (scale "
            << momentum_scale << ")\n";
  // The run must be a real test: grains collide, and the elastic energy is a visible share.
  EXPECT_GT(contact_samples, 50);
  EXPECT_GT(max_elastic_share, 1e-3);
  // physics.md section 8 / issue 2: total energy within 1e-4 relative over 1e5 steps.
  EXPECT_LT(worst, 1e-4);
  // Momentum: pair forces are equal and opposite, so only round-off changes it.
  EXPECT_LT(worst_momentum, 1e-12 * momentum_scale);
  // Frictionless: no torque, the grains never spin.
  for (const Vec3& w : engine->particles().angular_velocity) EXPECT_EQ(w, Vec3::Zero());
}

}  // namespace
}  // namespace meniscus::dem
