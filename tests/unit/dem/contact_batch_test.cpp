// The batched dry contact law (core/dem/src/contact_batch.hpp) against the one-pair evaluator
// it replaces in the dry pair loop: over random touching pairs (sticking, sliding, unloading,
// turning contacts, fresh contacts with no spring yet), every output and the updated spring
// have the same bits. Both are meant to do the same operations in the same order, so the
// tolerance is zero; the loop runs several steps so that the carried spring is exercised.
#include "contact_batch.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "meniscus/dem/effect_set.hpp"
#include "pair_force.hpp"

namespace meniscus::dem {
namespace {

constexpr EffectSet kDry{};

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct RandomContact {
  PairGrains grains;
  Vec3 d, v_rel, w_i, w_j;
  double depth;  // mean overlap [m]
};

TEST(ContactBatch, SameBitsAsTheOnePairEvaluator) {
  PairConstants k;
  k.effective_modulus = 1.14e8 / (2 * (1 - 0.35 * 0.35));
  k.tangential_ratio = 2 * (1 - 0.35) / (2 - 0.35);
  k.friction = 0.09;
  k.two_zeta = 0.4;
  k.dt = 1e-6;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(2.25e-4, 2.75e-4), unit(-1, 1), depth(1e-9, 2e-5);
  const std::size_t count = ContactBatch::kCapacity - 3;  // a partly filled batch
  std::vector<RandomContact> contacts(count);
  for (RandomContact& c : contacts) {
    const double ri = radius(rng), rj = radius(rng);
    c.grains = {ri, rj, 1050 * 4.19 * ri * ri * ri, 1050 * 4.19 * rj * rj * rj};
    Vec3 n(unit(rng), unit(rng), unit(rng));
    n.normalize();
    c.depth = depth(rng);
    c.d = n * (ri + rj - c.depth);
    // 1e-3 to 1 m/s: slow contacts stick, fast ones reach the Coulomb cap within a step or two.
    c.v_rel = Vec3(unit(rng), unit(rng), unit(rng)) * std::pow(10.0, -3 + 1.5 * (1 + unit(rng)));
    c.w_i = Vec3(unit(rng), unit(rng), unit(rng)) * 20.0;
    c.w_j = Vec3(unit(rng), unit(rng), unit(rng)) * 20.0;
  }
  std::vector<PairHistory<kDry>> history(count);
  ContactBatch batch;
  std::size_t sliding = 0, carried = 0;
  for (int step = 0; step < 6; ++step) {
    batch.size = 0;
    for (std::size_t m = 0; m < count; ++m) {
      RandomContact& c = contacts[m];
      // Turn and squeeze the contacts a little each step: the spring must be carried and
      // (for some) softened.
      const Vec3 n =
          (Eigen::AngleAxisd(0.01 * unit(rng), Vec3(unit(rng), unit(rng), unit(rng)).normalized()) *
           c.d)
              .normalized();
      c.d = n * (c.grains.radius_i + c.grains.radius_j - c.depth * (1 + 0.3 * unit(rng)));
      const Vec3 w = c.grains.radius_i * c.w_i + c.grains.radius_j * c.w_j;
      const auto index = static_cast<std::uint32_t>(m);
      batch.add(index, index, index, c.d, c.grains.radius_i, c.grains.radius_j, c.grains.mass_i,
                c.grains.mass_j, c.v_rel, w, history[m].tangential_force,
                history[m].tangential_stiffness);
      if (history[m].tangential_stiffness > 0) ++carried;
    }
    batch.evaluate(k);
    for (std::size_t m = 0; m < count; ++m) {
      SCOPED_TRACE(testing::Message() << "step " << step << ", contact " << m);
      const RandomContact& c = contacts[m];
      PairOutput<kDry> out;
      PairTally tally;
      ASSERT_TRUE(
          evaluate_pair<kDry>(k, c.grains, c.d, c.v_rel, c.w_i, c.w_j, history[m], out, tally));
      const double expected[] = {out.force.x(),
                                 out.force.y(),
                                 out.force.z(),
                                 out.normal_cross_tangential.x(),
                                 out.normal_cross_tangential.y(),
                                 out.normal_cross_tangential.z(),
                                 history[m].tangential_force.x(),
                                 history[m].tangential_force.y(),
                                 history[m].tangential_force.z(),
                                 history[m].tangential_stiffness,
                                 tally.max_overlap};
      const double got[] = {batch.fx[m],  batch.fy[m],        batch.fz[m],     batch.lx[m],
                            batch.ly[m],  batch.lz[m],        batch.ftx[m],    batch.fty[m],
                            batch.ftz[m], batch.stiffness[m], batch.overlap[m]};
      for (std::size_t q = 0; q < std::size(expected); ++q) {
        EXPECT_TRUE(same_bits(expected[q], got[q]))
            << "component " << q << ": " << expected[q] << " vs " << got[q];
      }
      const double r_star =
          c.grains.radius_i * c.grains.radius_j / (c.grains.radius_i + c.grains.radius_j);
      const double cap = k.friction * 4.0 / 3.0 * k.effective_modulus * std::sqrt(r_star) *
                         std::pow(tally.max_overlap, 1.5);
      if (history[m].tangential_force.norm() > 0.999 * cap) ++sliding;
    }
  }
  // The cases the selects stand for all occurred.
  EXPECT_GT(sliding, 0u);
  EXPECT_GT(carried, 0u);
}

}  // namespace
}  // namespace meniscus::dem
