// Capillary bridges in the pendular regime (physics.md section 3, issue 3): the two force-distance
// laws against their formulas, rupture at D0, the contact/separation hysteresis, and the
// equilibrium of two bonded grains at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "dem_test_support.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/dem/capillary.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "pair_force.hpp"

namespace meniscus::dem {
namespace {

constexpr EffectSet kWet = EffectSet::of<Capillary>();

// The lab's liquid (silicone oil, Gamma = 20.6 mN/m, theta = 3 deg) on d = 0.5 mm beads, with
// liquid content 0.03 and 6 bridges per grain: V = 2 eps (pi d^3 / 6) / 6 (physics.md section 3).
constexpr double kGamma = 0.0206;
const double kTheta = 3.0 * kPi / 180.0;
constexpr double kDiameter = 5e-4;
const double kVolume = 2 * 0.03 * (kPi * kDiameter * kDiameter * kDiameter / 6) / 6;

// The formulas as physics.md writes them, for grains of radii a and b (R = 2 R*).
double f0_formula(double a, double b) {
  const double radius = 2 * a * b / (a + b);
  return 2 * kPi * radius * kGamma * std::cos(kTheta);  // = pi d Gamma cos(theta) when a = b
}
double d0_formula() {
  return (1 + kTheta / 2) * std::cbrt(kVolume);
}
double maugis_formula(double a, double b, double h) {
  const double radius = 2 * a * b / (a + b);
  return f0_formula(a, b) * (1 - 1 / std::sqrt(1 + 2 * kVolume / (kPi * radius * h * h)));
}
double willett_formula(double a, double b, double h) {
  const double radius = 2 * a * b / (a + b);
  const double s = h * std::sqrt(radius / kVolume);
  return f0_formula(a, b) / (1 + 1.05 * s + 2.5 * s * s);
}

std::vector<double> twenty_gaps() {
  // Log-spaced from 1e-4 D0 to D0 (the law's whole range, h -> 0 to rupture).
  std::vector<double> gaps;
  for (int k = 0; k < 20; ++k) gaps.push_back(d0_formula() * std::pow(1e-4, 1.0 - k / 19.0));
  return gaps;
}

struct WetPair {
  double a, b;  // radii
  PairConstants k;
  PairGrains g{};
  PairHistory<kWet> history;
  PairOutput<kWet> out;
  PairTally tally;
  const Vec3 n = Vec3(0.6, 0.0, 0.8);  // n from j to i

  explicit WetPair(double radius_i = 0.5 * kDiameter, double radius_j = 0.5 * kDiameter,
                   CapillaryLaw law = CapillaryLaw::kMaugis)
      : a(radius_i), b(radius_j) {
    k.effective_modulus = 1e7 / (2 * (1 - 0.3 * 0.3));
    k.tangential_ratio = 2 * (1 - 0.3) / (2 - 0.3);
    k.friction = 0.3;
    k.two_zeta = 0;
    k.dt = 1e-7;
    k.of<Capillary>().surface_tension_cos = kGamma * std::cos(kTheta);
    k.of<Capillary>().bridge_volume = kVolume;
    k.of<Capillary>().rupture_distance = capillary::rupture_distance(kVolume, kTheta);
    k.of<Capillary>().law = law;
    const double mass = 1e-7;
    g = {a, b, mass, mass};
  }
  // Places the grains at gap h (negative = overlap) at rest and evaluates the pair; returns the
  // normal force on i (negative = attraction) and the gap as the law saw it.
  double at(double h, double* seen_gap = nullptr) {
    const Vec3 d = n * (a + b + h);
    evaluate_pair<kWet>(k, g, d, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), history, out, tally);
    if (seen_gap) *seen_gap = d.norm() - (a + b);
    return out.force.dot(n);
  }
  double hertz(double overlap) const {
    const double r_star = a * b / (a + b);
    return 4.0 / 3.0 * k.effective_modulus * std::sqrt(r_star) * std::pow(overlap, 1.5);
  }
};

// F0 of a pair is meniscus::formulas' (tests/unit/rheology/control_numbers_test.cpp).
TEST(Capillary, RuptureDistanceMatchesItsFormula) {
  // D0 = (1 + theta/2) V^(1/3) (Lian et al. 1993).
  EXPECT_NEAR(capillary::rupture_distance(kVolume, kTheta), d0_formula(), 1e-12 * d0_formula());
}

TEST(Capillary, ForceLawsMatchTheirFormulasAtTwentyGaps) {
  // Equal and unequal grains (the law uses R = 2 R*).
  for (auto [a, b] : {std::pair{0.25e-3, 0.25e-3}, std::pair{0.3e-3, 0.2e-3}}) {
    const double r_star = a * b / (a + b);
    const double f0 = formulas::pair_capillary_force_max(kGamma * std::cos(kTheta), r_star);
    for (double h : twenty_gaps()) {
      const double maugis = maugis_formula(a, b, h), willett = willett_formula(a, b, h);
      EXPECT_NEAR(capillary::maugis_force(f0, r_star, kVolume, h), maugis, 1e-12 * maugis)
          << "h = " << h;
      EXPECT_NEAR(capillary::willett_force(f0, r_star, kVolume, h), willett, 1e-12 * willett)
          << "h = " << h;
      EXPECT_EQ(capillary::bridge_force(CapillaryLaw::kMaugis, f0, r_star, kVolume, h),
                capillary::maugis_force(f0, r_star, kVolume, h));
      EXPECT_EQ(capillary::bridge_force(CapillaryLaw::kWillett, f0, r_star, kVolume, h),
                capillary::willett_force(f0, r_star, kVolume, h));
    }
    // Both laws tend to F0 as h -> 0 and decrease with h.
    EXPECT_NEAR(capillary::maugis_force(f0, r_star, kVolume, 1e-15), f0, 1e-6 * f0);
    EXPECT_NEAR(capillary::willett_force(f0, r_star, kVolume, 1e-15), f0, 1e-6 * f0);
  }
}

TEST(Capillary, PairForceOfABondedPairFollowsTheLaw) {
  for (CapillaryLaw law : {CapillaryLaw::kMaugis, CapillaryLaw::kWillett}) {
    for (auto [a, b] : {std::pair{0.25e-3, 0.25e-3}, std::pair{0.3e-3, 0.2e-3}}) {
      WetPair pair(a, b, law);
      pair.at(-1e-7);  // touch: the bridge forms
      ASSERT_TRUE(pair.history.of<Capillary>().bonded);
      for (double h : twenty_gaps()) {
        double seen = 0;
        const double f = pair.at(h, &seen);
        const double expected =
            law == CapillaryLaw::kMaugis ? maugis_formula(a, b, seen) : willett_formula(a, b, seen);
        // Attractive along n, magnitude the law, and purely normal (no tangential capillary force).
        EXPECT_NEAR(-f, expected, 1e-12 * expected) << "h = " << h;
        EXPECT_NEAR((pair.out.force - f * pair.n).norm(), 0, 1e-13 * expected);
        ASSERT_TRUE(pair.history.of<Capillary>().bonded) << "h = " << h;
      }
    }
  }
}

TEST(Capillary, BridgeBreaksExactlyAtTheRuptureDistance) {
  const double r_star = 0.125e-3;
  PairConstants k;
  k.of<Capillary>().surface_tension_cos = kGamma * std::cos(kTheta);
  k.of<Capillary>().bridge_volume = kVolume;
  k.of<Capillary>().rupture_distance = d0_formula();
  // physics.md: "it breaks when h exceeds D0": intact at D0, gone at the next double above it.
  const auto at_d0 = apart_force<kWet>(k, r_star, 1e-7, d0_formula(), 0.0);
  EXPECT_TRUE(at_d0.intact);
  EXPECT_NEAR(-at_d0.normal, maugis_formula(0.25e-3, 0.25e-3, d0_formula()),
              1e-12 * f0_formula(0.25e-3, 0.25e-3));
  const auto beyond = apart_force<kWet>(k, r_star, 1e-7, std::nextafter(d0_formula(), 1.0), 0.0);
  // (Its force is computed anyway, so that the batch loop has no branch, and discarded.)
  EXPECT_FALSE(beyond.intact);

  // Through the pair law: just inside D0 the law acts, just beyond it the bridge is gone.
  WetPair pair;
  pair.at(-1e-7);
  EXPECT_LT(pair.at(d0_formula() * (1 - 1e-9)), 0);
  EXPECT_TRUE(pair.history.of<Capillary>().bonded);
  EXPECT_EQ(pair.at(d0_formula() * (1 + 1e-9)), 0);
  EXPECT_FALSE(pair.history.of<Capillary>().bonded);
  EXPECT_EQ(pair.out.force, Vec3::Zero());
}

TEST(Capillary, HysteresisFormsOnContactPersistsToRuptureThenIsGone) {
  WetPair pair;
  const double d0 = d0_formula();
  const double f0 = f0_formula(pair.a, pair.b);
  // 1. Approaching from 2 D0: nothing acts before contact.
  for (double h = 2 * d0; h > 1e-4 * d0; h *= 0.8) {
    EXPECT_EQ(pair.at(h), 0.0) << "approach, h = " << h;
    EXPECT_FALSE(pair.history.of<Capillary>().bonded);
  }
  // 2. Contact: F_N = F_H - F0 (DMT-like, no damping here).
  const double overlap = 2e-7;
  double seen = 0;
  const double in_contact = pair.at(-overlap, &seen);
  EXPECT_NEAR(in_contact, pair.hertz(-seen) - f0, 1e-12 * f0);
  EXPECT_TRUE(pair.history.of<Capillary>().bonded);
  // 3. Separating: the law up to D0, then nothing.
  for (double h = 1e-4 * d0; h < d0; h *= 1.25) {
    const double f = pair.at(h, &seen);
    EXPECT_NEAR(-f, maugis_formula(pair.a, pair.b, seen), 1e-12 * f0) << "separating, h = " << h;
  }
  EXPECT_EQ(pair.at(1.01 * d0), 0.0);
  EXPECT_FALSE(pair.history.of<Capillary>().bonded);
  // 4. Coming back without touching: still nothing (the bridge does not re-form at a distance).
  for (double h = 1.01 * d0; h > 1e-4 * d0; h *= 0.8) EXPECT_EQ(pair.at(h), 0.0) << "h = " << h;
  // 5. Re-contact re-forms the bridge.
  pair.at(-overlap);
  EXPECT_TRUE(pair.history.of<Capillary>().bonded);
  const double f = pair.at(0.5 * d0, &seen);
  EXPECT_NEAR(-f, maugis_formula(pair.a, pair.b, seen), 1e-12 * f0);
}

TEST(Capillary, PullingBondedGrainsApartNeedsF0) {
  // The largest attraction along a quasi-static separation path, from the equilibrium overlap to
  // rupture, is F0: F_H - F0 -> -F0 as the overlap closes, and the law -> F0 as h -> 0+.
  WetPair pair;
  const double f0 = f0_formula(pair.a, pair.b);
  const double r_star = pair.a * pair.b / (pair.a + pair.b);
  const double overlap_eq =
      std::pow(3 * f0 / (4 * pair.k.effective_modulus * std::sqrt(r_star)), 2.0 / 3.0);
  double strongest = 0;
  for (double x = 1.0; x > 1e-9; x *= 0.9)
    strongest = std::max(strongest, -pair.at(-x * overlap_eq));
  for (double h = 1e-12; h < d0_formula(); h *= 1.1) strongest = std::max(strongest, -pair.at(h));
  EXPECT_LE(strongest, f0 * (1 + 1e-12));
  EXPECT_GE(strongest, f0 * (1 - 1e-6));
}

TEST(Capillary, BondedGrainsAtRestSitWhereHertzBalancesF0) {
  // Two equal grains, touching, at rest, damped: they settle at the overlap where
  // F_H = (4/3) E* sqrt(R*) delta^(3/2) = F0, i.e. delta = (3 F0 / (4 E* sqrt(R*)))^(2/3).
  testing::FixedBoxMaterial mat;
  mat.diameter_m = kDiameter;
  mat.density_kg_m3 = 1050;
  mat.young_modulus_pa = 1e7;
  mat.poisson_ratio = 0.3;
  mat.damping_ratio = 0.5;
  const double radius = 0.5 * kDiameter, r_star = 0.5 * radius;
  const double mass = testing::sphere_mass(radius, mat.density_kg_m3);
  const double e_star = mat.young_modulus_pa / (2 * (1 - mat.poisson_ratio * mat.poisson_ratio));
  const double f0 = f0_formula(radius, radius);
  const double overlap_eq = std::pow(3 * f0 / (4 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
  // Oscillation about the equilibrium: omega = sqrt(k_n / m*), k_n = 2 E* sqrt(R* delta).
  const double omega = std::sqrt(2 * e_star * std::sqrt(r_star * overlap_eq) / (0.5 * mass));
  const double dt = 2 * kPi / omega / 200;

  auto params = testing::fixed_box_params(2, mat, dt, 0.1 * kDiameter);
  params.effects.get<Capillary>() = CapillaryParams{kGamma, kTheta, kVolume, CapillaryLaw::kMaugis};
  const double side = 12 * kDiameter;
  ShearBox box;
  box.length = Vec3(side, side, side);
  Particles grains;
  grains.resize(2);
  const Vec3 axis = Vec3(1, 2, 2).normalized();
  const Vec3 centre(0.5 * side, 0.5 * side, 0.5 * side);
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? -1.0 : 1.0;
    // Start barely touching (a tenth of the equilibrium overlap).
    grains.position[k] = centre + sign * (radius - 0.05 * overlap_eq) * axis;
    grains.radius[k] = radius;
    grains.mass[k] = mass;
    grains.id[k] = k;
  }
  auto engine = testing::make_fixed_engine(params, grains, box);
  EXPECT_EQ(engine->effect_names(), (std::vector<std::string>{"contact", "capillary"}));
  EXPECT_NEAR(engine->interaction_range_m(), d0_formula(), 1e-12 * d0_formula());
  // exp(-zeta omega t) at t = 100 periods: far below round-off.
  engine->advance(20000);
  const Particles& p = engine->particles();
  const double overlap =
      2 * radius - engine->box().minimum_image(p.position[0] - p.position[1]).norm();
  std::cout << "bonded pair at rest: overlap " << overlap << " m, analytic " << overlap_eq
            << " m, rel. dev. " << overlap / overlap_eq - 1 << "\n";
  EXPECT_NEAR(overlap / overlap_eq, 1.0, 1e-8);
  EXPECT_LT((p.velocity[0] - p.velocity[1]).norm(), 1e-12);
  EXPECT_NEAR(engine->measure().bridges_per_grain, 1.0, 1e-15);  // 2 bridges / N = 2 * 1 / 2
}

// Viscous bridge (physics.md section 4, Pitois et al. 2000):
//   F_v = -6 pi eta R^2 v_n / max(h, h_min) * (1 - 1/sqrt(1 + 2V/(pi R h^2)))^2,
// added to the capillary law for 0 < h <= D0. The engine applies the coefficient c as an implicit
// step would, c / (1 + c dt / m*); with c dt / m* < 1e-14 here that is c to 1e-14.
TEST(ViscousBridge, BondedSeparatingPairFeelsThePitoisForce) {
  constexpr EffectSet kViscous = EffectSet::of<Capillary, ViscousBridge>();
  const double eta = 0.05, h_min = 5e-7;  // the lab's oil; h_min = 1e-3 d
  const double a = 0.25e-3, b = 0.25e-3, radius = 2 * a * b / (a + b);
  PairConstants k;
  k.effective_modulus = 1e7 / (2 * (1 - 0.09));
  k.tangential_ratio = 2 * (1 - 0.3) / (2 - 0.3);
  k.dt = 1e-15;
  k.of<Capillary>().surface_tension_cos = kGamma * std::cos(kTheta);
  k.of<Capillary>().bridge_volume = kVolume;
  k.of<Capillary>().rupture_distance = d0_formula();
  k.of<ViscousBridge>().viscosity = eta;
  k.of<ViscousBridge>().min_gap = h_min;
  const PairGrains g{a, b, 1.0, 1.0};  // m* = 0.5 kg: c dt / m* ~ 1e-16
  const Vec3 n(0, 0, 1);
  for (double v_n : {1e-3, -2e-2}) {
    for (double h : twenty_gaps()) {
      PairHistory<kViscous> history;
      history.of<Capillary>().bonded = 1;
      PairOutput<kViscous> out;
      PairTally tally;
      const Vec3 d = n * (a + b + h);
      const double seen = d.norm() - (a + b);
      evaluate_pair<kViscous>(k, g, d, v_n * n, Vec3::Zero(), Vec3::Zero(), history, out, tally);
      const double shape = 1 - 1 / std::sqrt(1 + 2 * kVolume / (kPi * radius * seen * seen));
      const double viscous =
          -6 * kPi * eta * radius * radius * v_n / std::max(seen, h_min) * shape * shape;
      const double expected = -maugis_formula(a, b, seen) + viscous;
      EXPECT_NEAR(out.force.dot(n), expected, 1e-12 * std::abs(expected))
          << "h = " << h << ", v_n = " << v_n;
    }
  }
}

TEST(Capillary, ScenePlanDerivesF0AndD0FromTheLiquidContent) {
  const v1::Scene scene = scene::parse_scene_json(R"({
    "name": "wet",
    "grains": { "count": 500, "diameter_m": 0.0005, "polydispersity": 0.05, "density_kg_m3": 1050 },
    "material": { "young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": 0.09,
                  "restitution": 0.5, "stiffness_level": 1e4 },
    "effects": { "capillary": { "surface_tension_n_m": 0.0206, "contact_angle_deg": 3,
                                "liquid_content": 0.03, "bridges_per_grain": 6 } },
    "shear": { "inertial_number": 0.05, "reduced_pressure": 1.0 },
    "run": { "strain": 1 }
  })");
  const scene::RunPlan plan = scene::plan_run(scene, 1);
  const double f0 = kPi * kDiameter * kGamma * std::cos(kTheta);
  ASSERT_TRUE(plan.capillary_force_n.has_value());
  EXPECT_NEAR(*plan.capillary_force_n, f0, 1e-12 * f0);
  ASSERT_TRUE(plan.engine.effects.has<Capillary>());
  EXPECT_NEAR(plan.engine.effects.get<Capillary>()->bridge_volume_m3, kVolume, 1e-12 * kVolume);
  ASSERT_TRUE(plan.rupture_distance_m.has_value());
  EXPECT_NEAR(*plan.rupture_distance_m, d0_formula(), 1e-12 * d0_formula());
  // P* = sigma_n d^2 / F0 = 1: sigma_n = F0 / d^2 (129.4 Pa for the lab's oil, physics.md s. 1).
  EXPECT_NEAR(plan.normal_stress_pa, f0 / (kDiameter * kDiameter), 1e-12 * plan.normal_stress_pa);
  // physics.md section 1 quotes 129.4 Pa at theta = 0; cos(3 deg) lowers it by 0.14 %.
  EXPECT_NEAR(plan.normal_stress_pa, 129.4 * std::cos(kTheta), 0.05);
}

}  // namespace
}  // namespace meniscus::dem
