// The batched pair law (core/dem/src/contact_batch.hpp) against the one-pair evaluator it
// replaces in the pair loop: over random pairs, every output and the updated history have the
// same bits. Both are meant to do the same operations in the same order, so the tolerance is
// zero; each test runs several steps so that the carried springs and bonds are exercised.
// - dry: sticking, sliding, unloading, turning contacts, fresh contacts with no spring yet;
// - wet (capillary + viscous bridge + rolling resistance, both capillary laws): the same contacts
//   with their bridges, bonded pairs apart within the bridge's reach, bridges that rupture,
//   fresh bridges, and turning grains for the rolling spring.
#include "contact_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "meniscus/dem/effect_set.hpp"
#include "pair_force.hpp"

namespace meniscus::dem {
namespace {

constexpr EffectSet kDry{};
constexpr EffectSet kWet = EffectSet::of<Capillary, ViscousBridge, RollingResistance>();

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same(const Vec3& expected, const Vec3& got, const char* what) {
  for (int q = 0; q < 3; ++q)
    EXPECT_TRUE(same_bits(expected[q], got[q]))
        << what << "[" << q << "]: " << expected[q] << " vs " << got[q];
}

// Everything the pair loop reads of a pair's history and output, field by field.
template <EffectSet E>
void expect_same(const PairHistory<E>& expected, const PairHistory<E>& got) {
  expect_same(expected.tangential_force, got.tangential_force, "spring");
  EXPECT_TRUE(same_bits(expected.tangential_stiffness, got.tangential_stiffness));
  if constexpr (E.has<Capillary>()) {
    EXPECT_EQ(expected.template of<Capillary>().bonded, got.template of<Capillary>().bonded);
  }
  if constexpr (E.has<RollingResistance>()) {
    expect_same(expected.template of<RollingResistance>().rolling_torque(),
                got.template of<RollingResistance>().rolling_torque(), "rolling spring");
  }
}
template <EffectSet E>
void expect_same(const PairOutput<E>& expected, const PairOutput<E>& got) {
  expect_same(expected.force, got.force, "force");
  expect_same(expected.normal_cross_tangential, got.normal_cross_tangential, "n x F_t");
  if constexpr (E.has<RollingResistance>()) {
    expect_same(expected.template of<RollingResistance>().rolling_torque(),
                got.template of<RollingResistance>().rolling_torque(), "couple");
  }
}

// The dry law of 0.5 mm polystyrene beads.
PairConstants dry_constants() {
  PairConstants k;
  k.effective_modulus = 1.14e8 / (2 * (1 - 0.35 * 0.35));
  k.tangential_ratio = 2 * (1 - 0.35) / (2 - 0.35);
  k.friction = 0.09;
  k.two_zeta = 0.4;
  k.dt = 1e-6;
  return k;
}

// The lab's silicone oil (Gamma = 20.6 mN/m, theta = 3 deg, eta = 0.05 Pa s), liquid content
// 0.03 on 0.5 mm beads, rolling coefficient 0.05.
PairConstants wet_constants(CapillaryLaw law) {
  PairConstants k = dry_constants();
  const double volume = 2 * 0.03 * (kPi * 1.25e-10 / 6) / 6;
  k.of<Capillary>() = Capillary::constants({0.0206, 3.0 * kPi / 180.0, volume, law});
  k.of<ViscousBridge>() = ViscousBridge::constants({0.05, 1e-8});
  k.of<RollingResistance>() = RollingResistance::constants({0.05});
  return k;
}

template <EffectSet E>
bool bonded(const PairHistory<E>& h) {
  if constexpr (kHoldsApart<E>) return h.template of<Capillary>().bonded;
  return false;
}

struct RandomPair {
  PairGrains grains;
  Vec3 d, v_rel, w_i, w_j;
};

struct Cases {
  std::size_t contacts = 0, sliding = 0, carried = 0, bridges = 0, ruptured = 0, formed = 0;
  std::size_t rolling_capped = 0;  // rolling springs at their cap mu_r R* F_H
};

// Steps of random pairs through both evaluators. `apart` is the chance that a pair is apart in a
// step, at a gap up to 1.3 times `reach` (beyond it a bridge ruptures).
template <EffectSet E>
Cases compare_over_steps(const PairConstants& k, double apart, double reach, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(2.25e-4, 2.75e-4), unit(-1, 1), depth(1e-9, 2e-5),
      chance(0, 1);
  // A partly filled batch of each kind.
  const std::size_t count = kBatchCapacity - 3;
  std::vector<RandomPair> pairs(count);
  for (RandomPair& p : pairs) {
    const double ri = radius(rng), rj = radius(rng);
    p.grains = {ri, rj, 1050 * 4.19 * ri * ri * ri, 1050 * 4.19 * rj * rj * rj};
    p.d = Vec3(unit(rng), unit(rng), unit(rng)).normalized() * (ri + rj);
    // 1e-3 to 1 m/s: slow contacts stick, fast ones reach the Coulomb cap within a step or two.
    p.v_rel = Vec3(unit(rng), unit(rng), unit(rng)) * std::pow(10.0, -3 + 1.5 * (1 + unit(rng)));
    p.w_i = Vec3(unit(rng), unit(rng), unit(rng)) * 20.0;
    p.w_j = Vec3(unit(rng), unit(rng), unit(rng)) * 20.0;
  }
  std::vector<PairHistory<E>> expected_history(count), history(count);
  Cases cases;
  for (int step = 0; step < 8; ++step) {
    PairBatches<E> batches;
    // Turn each pair a little and set its distance: touching (squeezed or unloading) or apart.
    for (std::size_t m = 0; m < count; ++m) {
      RandomPair& p = pairs[m];
      const Vec3 n =
          (Eigen::AngleAxisd(0.01 * unit(rng), Vec3(unit(rng), unit(rng), unit(rng)).normalized()) *
           p.d)
              .normalized();
      const double contact = p.grains.radius_i + p.grains.radius_j;
      const double gap = chance(rng) < apart ? 1.3 * reach * chance(rng) + 1e-12 : -depth(rng);
      p.d = n * (contact + gap);
      const auto index = static_cast<std::uint32_t>(m);
      const PairBatchInput input{
          index,           index,          index, p.d, p.grains.radius_i, p.grains.radius_j,
          p.grains.mass_i, p.grains.mass_j};
      if (gap < 0) {
        batches.contacts.add(input, p.v_rel, p.w_i, p.w_j, history[m]);
        if (history[m].tangential_stiffness > 0) ++cases.carried;
      } else if (bonded(history[m])) {
        if constexpr (kHoldsApart<E>) batches.bridges.add(input, [&] { return p.v_rel; });
      } else if (history[m].tangential_stiffness != 0) {
        history[m] = PairHistory<E>{};  // as the pair loop does
      }
    }
    batches.contacts.evaluate(k);
    if constexpr (kHoldsApart<E>) batches.bridges.evaluate(k);

    std::size_t contact = 0, bridge = 0;
    for (std::size_t m = 0; m < count; ++m) {
      SCOPED_TRACE(testing::Message() << "step " << step << ", pair " << m);
      const RandomPair& p = pairs[m];
      PairOutput<E> expected, got;
      PairTally tally;
      const bool was_bonded = bonded(expected_history[m]);
      const bool interacting =
          evaluate_pair<E>(k, p.grains, p.d, p.v_rel, p.w_i, p.w_j, expected_history[m], expected,
                           tally) != Interaction::kNone;
      if (contact < batches.contacts.size && batches.contacts.pair[contact] == m) {
        EXPECT_TRUE(interacting);
        batches.contacts.finish(contact, k, history[m], got);
        EXPECT_TRUE(same_bits(tally.max_overlap, batches.contacts.overlap[contact]));
        ++contact;
        ++cases.contacts;
        if (kHoldsApart<E> && !was_bonded) ++cases.formed;
        const double cap = k.friction * 4.0 / 3.0 * k.effective_modulus *
                           std::sqrt(p.grains.radius_i * p.grains.radius_j /
                                     (p.grains.radius_i + p.grains.radius_j)) *
                           std::pow(tally.max_overlap, 1.5);
        if (history[m].tangential_force.norm() > 0.999 * cap) ++cases.sliding;
        if constexpr (E.template has<RollingResistance>()) {
          const double r_star =
              p.grains.radius_i * p.grains.radius_j / (p.grains.radius_i + p.grains.radius_j);
          const double rolling_cap =
              k.of<RollingResistance>().coefficient * r_star * cap / k.friction;
          if (history[m].template of<RollingResistance>().rolling_torque().norm() >
              0.999 * rolling_cap)
            ++cases.rolling_capped;
        }
      } else if constexpr (kHoldsApart<E>) {
        if (bridge < batches.bridges.size && batches.bridges.pair[bridge] == m) {
          EXPECT_EQ(interacting, batches.bridges.finish(bridge, history[m]));
          got.force = batches.bridges.force(bridge);  // a bridge's whole output
          ++bridge;
          ++(interacting ? cases.bridges : cases.ruptured);
        } else {
          EXPECT_FALSE(interacting);  // apart and never bonded: the loop skips it
          continue;
        }
      } else {
        EXPECT_FALSE(interacting);
        continue;
      }
      expect_same(expected_history[m], history[m]);
      if (interacting) expect_same(expected, got);
    }
  }
  return cases;
}

TEST(ContactBatch, DryLawHasTheBitsOfTheOnePairEvaluator) {
  const Cases cases = compare_over_steps<kDry>(dry_constants(), 0.0, 0.0, 11);
  // The cases the selects stand for all occurred.
  EXPECT_GT(cases.sliding, 0u);
  EXPECT_GT(cases.carried, 0u);
}

TEST(ContactBatch, WetLawsHaveTheBitsOfTheOnePairEvaluator) {
  for (const CapillaryLaw law : {CapillaryLaw::kMaugis, CapillaryLaw::kWillett}) {
    SCOPED_TRACE(law == CapillaryLaw::kMaugis ? "Maugis" : "Willett");
    const PairConstants k = wet_constants(law);
    const Cases cases = compare_over_steps<kWet>(k, 0.45, k.of<Capillary>().rupture_distance, 12);
    EXPECT_GT(cases.sliding, 0u);
    EXPECT_GT(cases.carried, 0u);
    EXPECT_GT(cases.formed, 0u);
    EXPECT_GT(cases.bridges, 0u);
    EXPECT_GT(cases.ruptured, 0u);
    EXPECT_GT(cases.rolling_capped, 0u);
  }
}

// The capillary bridge alone (wet-quick's law): its bridges carry no motion (no viscous term).
TEST(ContactBatch, CapillaryAloneHasTheBitsOfTheOnePairEvaluator) {
  constexpr EffectSet kCapillary = EffectSet::of<Capillary>();
  static_assert(!BridgeBatch<kCapillary>::kMotion && BridgeBatch<kWet>::kMotion);
  for (const CapillaryLaw law : {CapillaryLaw::kMaugis, CapillaryLaw::kWillett}) {
    SCOPED_TRACE(law == CapillaryLaw::kMaugis ? "Maugis" : "Willett");
    const PairConstants k = wet_constants(law);
    const Cases cases =
        compare_over_steps<kCapillary>(k, 0.45, k.of<Capillary>().rupture_distance, 13);
    EXPECT_GT(cases.sliding, 0u);
    EXPECT_GT(cases.formed, 0u);
    EXPECT_GT(cases.bridges, 0u);
    EXPECT_GT(cases.ruptured, 0u);
  }
}

// Rolling resistance alone (its benchmark row): the couple's spring on the batch's lanes.
TEST(ContactBatch, RollingAloneHasTheBitsOfTheOnePairEvaluator) {
  constexpr EffectSet kRolling = EffectSet::of<RollingResistance>();
  PairConstants k = dry_constants();
  k.of<RollingResistance>() = RollingResistance::constants({0.05});
  const Cases cases = compare_over_steps<kRolling>(k, 0.2, 1e-5, 14);
  EXPECT_GT(cases.sliding, 0u);
  EXPECT_GT(cases.carried, 0u);
  EXPECT_GT(cases.rolling_capped, 0u);
  EXPECT_LT(cases.rolling_capped, cases.contacts);  // and springs below the cap
}

}  // namespace
}  // namespace meniscus::dem
