// The tangential contact law (physics.md section 2), white-box through evaluate_pair at a fixed
// overlap: incremental Mindlin spring, Coulomb cap at mu F_H, the stored force carried as the
// contact turns, and its scaling by k_t(new) / k_t(old) on unloading.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "meniscus/dem/effect_set.hpp"
#include "pair_force.hpp"

namespace meniscus::dem {
namespace {

constexpr EffectSet kDry{};

struct SlidingContact {
  // Grains of 1 mm, E = 1e7 Pa, nu = 0.3, mu = 0.4, no damping (the normal force is F_H exactly).
  double radius = 5e-4;
  double mass = 1.3e-6;
  double young = 1e7, nu = 0.3, mu = 0.4;
  double dt = 1e-6;
  PairConstants k;
  PairGrains g{};
  PairHistory<kDry> history;
  PairOutput<kDry> out;
  PairTally tally;

  SlidingContact() {
    k.effective_modulus = young / (2 * (1 - nu * nu));
    k.tangential_ratio = 2 * (1 - nu) / (2 - nu);
    k.friction = mu;
    k.two_zeta = 0;
    k.dt = dt;
    g = {radius, radius, mass, mass};
  }
  double r_star() const { return 0.5 * radius; }
  // physics.md section 2: F_H = (4/3) E* sqrt(R*) delta^(3/2), k_n = 2 E* sqrt(R* delta),
  // k_t = 2 (1 - nu) / (2 - nu) k_n.
  double hertz(double overlap) const {
    return 4.0 / 3.0 * k.effective_modulus * std::sqrt(r_star()) * std::pow(overlap, 1.5);
  }
  double k_t(double overlap) const {
    return k.tangential_ratio * 2 * k.effective_modulus * std::sqrt(r_star() * overlap);
  }
  // One step with the normal along `n` at `overlap` and grain i sliding at `v_t` relative to j.
  void step(const Vec3& n, double overlap, const Vec3& v_t) {
    const Vec3 d = n * (2 * radius - overlap);
    evaluate_pair<kDry>(k, g, d, v_t, Vec3::Zero(), Vec3::Zero(), history, out, tally);
  }
  Vec3 tangential(const Vec3& n) const { return out.force - n * out.force.dot(n); }
};

const Vec3 kNormal(0, 1, 0);  // n from j to i along +y
const Vec3 kPush(1, 0, 0);    // grain i pushed along +x

TEST(SlidingThreshold, BelowTheCapTheContactSticksElastically) {
  SlidingContact c;
  const double overlap = 1e-6;
  const double f_h = c.hertz(overlap), kt = c.k_t(overlap);
  const double v = 1e-3;                   // per step the spring stretches by v dt = 1e-9 m
  const double slip_at = c.mu * f_h / kt;  // displacement at which sliding starts
  const int steps = static_cast<int>(0.8 * slip_at / (v * c.dt));
  ASSERT_GT(steps, 100);
  for (int s = 1; s <= steps; ++s) {
    c.step(kNormal, overlap, v * kPush);
    // Elastic: |F_t| = k_t * (accumulated tangential displacement), opposing it.
    const double expected = kt * s * v * c.dt;
    const Vec3 ft = c.tangential(kNormal);
    ASSERT_NEAR(ft.norm(), expected, 1e-12 * expected) << "step " << s;
    ASSERT_NEAR(ft.normalized().dot(kPush), -1.0, 1e-15);
    ASSERT_NEAR(c.out.force.dot(kNormal), f_h, 1e-12 * f_h);  // normal force is F_H
  }
  // Still elastic: moving back by the same displacement unloads the spring to zero.
  for (int s = 0; s < steps; ++s) c.step(kNormal, overlap, -v * kPush);
  EXPECT_LT(c.tangential(kNormal).norm(), 1e-9 * c.mu * f_h);
}

TEST(SlidingThreshold, AboveTheCapTheContactSlidesAtMuTimesHertz) {
  SlidingContact c;
  const double overlap = 1e-6;
  const double f_h = c.hertz(overlap), kt = c.k_t(overlap);
  const double v = 1e-3;
  const double slip_at = c.mu * f_h / kt;
  const int steps = static_cast<int>(3 * slip_at / (v * c.dt));
  bool slid = false;
  for (int s = 1; s <= steps; ++s) {
    c.step(kNormal, overlap, v * kPush);
    const double elastic = kt * s * v * c.dt;
    const double ft = c.tangential(kNormal).norm();
    if (elastic > c.mu * f_h) {
      // Coulomb: |F_t| = mu F_H exactly (physics.md section 2), opposing the motion.
      slid = true;
      ASSERT_NEAR(ft, c.mu * f_h, 1e-12 * f_h) << "step " << s;
      ASSERT_NEAR(c.tangential(kNormal).normalized().dot(kPush), -1.0, 1e-15);
    } else {
      ASSERT_NEAR(ft, elastic, 1e-12 * elastic) << "step " << s;
    }
  }
  ASSERT_TRUE(slid);
  // After sliding the spring holds mu F_H; reversing unloads it from there by k_t per metre.
  const int back = 10;
  for (int s = 0; s < back; ++s) c.step(kNormal, overlap, -v * kPush);
  const double expected = c.mu * f_h - kt * back * v * c.dt;
  EXPECT_NEAR(c.tangential(kNormal).norm(), expected, 1e-10 * c.mu * f_h);
}

TEST(SlidingThreshold, ThresholdUsesTheElasticForceNotTheDampedOne) {
  // With damping, the normal force is F_H + F_D but the cap stays mu F_H (physics.md section 2).
  SlidingContact c;
  c.k.two_zeta = 2 * 0.5;
  const double overlap = 1e-6;
  const double f_h = c.hertz(overlap);
  // Approaching at 1 mm/s (F_D > 0) while sliding fast enough to saturate in one step.
  const Vec3 v = -1e-3 * kNormal + 10.0 * kPush;
  const Vec3 d = kNormal * (2 * c.radius - overlap);
  evaluate_pair<kDry>(c.k, c.g, d, v, Vec3::Zero(), Vec3::Zero(), c.history, c.out, c.tally);
  EXPECT_GT(c.out.force.dot(kNormal), f_h * (1 + 1e-6));
  EXPECT_NEAR(c.tangential(kNormal).norm(), c.mu * f_h, 1e-12 * f_h);
}

TEST(SlidingThreshold, StoredForceTurnsWithTheContactKeepingItsMagnitude) {
  SlidingContact c;
  const double overlap = 1e-6;
  const double f_h = c.hertz(overlap);
  for (int s = 0; s < 200; ++s) c.step(kNormal, overlap, 1e-3 * kPush);
  const Vec3 before = c.tangential(kNormal);
  ASSERT_LT(before.norm(), c.mu * f_h);  // still sticking
  // Rotate the contact by theta about z, with no relative motion: the stored force is carried
  // onto the new tangent plane and keeps its magnitude, i.e. it turns by theta as well.
  for (double theta : {1e-4, 0.01, 0.2}) {
    SlidingContact turned = c;
    const Vec3 n(-std::sin(theta), std::cos(theta), 0);
    turned.step(n, overlap, Vec3::Zero());
    const Vec3 ft = turned.tangential(n);
    const Vec3 expected = before.norm() * -Vec3(std::cos(theta), std::sin(theta), 0);
    EXPECT_NEAR(ft.norm(), before.norm(), 1e-12 * before.norm()) << "theta " << theta;
    EXPECT_NEAR((ft - expected).norm(), 0, 1e-12 * before.norm()) << "theta " << theta;
    EXPECT_NEAR(turned.out.force.dot(n), f_h, 1e-12 * f_h);  // and no normal component leaks
  }
  // An out-of-plane tilt (about x) too: magnitude kept, force in the new tangent plane.
  SlidingContact tilted = c;
  const Vec3 n = Vec3(0, 1, 0.3).normalized();
  tilted.step(n, overlap, Vec3::Zero());
  EXPECT_NEAR(tilted.tangential(n).norm(), before.norm(), 1e-12 * before.norm());
  EXPECT_NEAR(tilted.history.tangential_force.dot(n), 0, 1e-12 * before.norm());
}

TEST(SlidingThreshold, UnloadingScalesTheStoredForceByTheStiffnessRatio) {
  SlidingContact c;
  const double overlap = 1e-6;
  const double f_h = c.hertz(overlap);
  const double target = 0.2 * c.mu * f_h;  // well below the cap, also after unloading
  const double v = 1e-3;
  const int steps = static_cast<int>(target / (c.k_t(overlap) * v * c.dt));
  for (int s = 0; s < steps; ++s) c.step(kNormal, overlap, v * kPush);
  const double before = c.tangential(kNormal).norm();

  // Unloading: delta -> delta/2, k_t(new)/k_t(old) = sqrt(1/2) (Mindlin, physics.md section 2).
  SlidingContact unloaded = c;
  unloaded.step(kNormal, 0.5 * overlap, Vec3::Zero());
  const double ratio = unloaded.k_t(0.5 * overlap) / c.k_t(overlap);
  EXPECT_NEAR(ratio, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(unloaded.tangential(kNormal).norm(), before * ratio, 1e-12 * before);
  EXPECT_LT(unloaded.tangential(kNormal).norm(), c.mu * unloaded.hertz(0.5 * overlap));

  // Loading (delta -> 2 delta) leaves the stored force as it is.
  SlidingContact loaded = c;
  loaded.step(kNormal, 2 * overlap, Vec3::Zero());
  EXPECT_NEAR(loaded.tangential(kNormal).norm(), before, 1e-12 * before);

  // Unload then reload to the start: no elastic energy is created, the force ends lower.
  SlidingContact cycle = c;
  cycle.step(kNormal, 0.5 * overlap, Vec3::Zero());
  cycle.step(kNormal, overlap, Vec3::Zero());
  EXPECT_NEAR(cycle.tangential(kNormal).norm(), before * ratio, 1e-12 * before);
}

TEST(SlidingThreshold, SeparatedDryGrainsFeelNothingAndForget) {
  SlidingContact c;
  for (int s = 0; s < 50; ++s) c.step(kNormal, 1e-6, 1e-3 * kPush);
  ASSERT_GT(c.history.tangential_force.norm(), 0);
  c.step(kNormal, -1e-9, 1e-3 * kPush);  // a gap of 1 nm
  EXPECT_EQ(c.out.force, Vec3::Zero());
  EXPECT_EQ(c.history.tangential_force, Vec3::Zero());
  EXPECT_EQ(c.history.tangential_stiffness, 0.0);
}

// A contact of SlidingContact's grains with rolling resistance (mu_r = 0.05).
struct RollingContact {
  static constexpr EffectSet kRolling = EffectSet::of<RollingResistance>();
  SlidingContact c;
  PairConstants k = c.k;
  PairHistory<kRolling> history;
  PairOutput<kRolling> out;
  PairTally tally;

  RollingContact() { k.of<RollingResistance>().coefficient = 0.05; }
  // physics.md section 4: |M_r| <= mu_r R* F_H.
  double cap(double overlap) const {
    return k.of<RollingResistance>().coefficient * c.r_star() * c.hertz(overlap);
  }
  // One step at separation d (from j to i), grain i turning at w_i, j at rest; the couple on i.
  Vec3 step(const Vec3& d, const Vec3& w_i) {
    evaluate_pair<kRolling>(k, c.g, d, Vec3::Zero(), w_i, Vec3::Zero(), history, out, tally);
    return out.of<RollingResistance>().rolling_torque();
  }
};

// Rolling resistance (physics.md section 4): a torque opposing relative rolling, capped at
// mu_r R* F_H; below the cap the engine's elastic-plastic spring (Ai et al. 2011, type C) has
// stiffness k_r = k_t R*^2, so |M_r| grows by k_r * omega_roll * dt per step.
TEST(RollingResistance, TorqueOpposesRollingAndIsCappedAtMuRTimesRStarTimesHertz) {
  RollingContact r;
  const double overlap = 1e-6, r_star = r.c.r_star();
  const double k_r = r.c.k_t(overlap) * r_star * r_star;
  const double cap = r.cap(overlap);
  const Vec3 w_i(0, 0, 2.0);  // rolling about z, normal along y
  const Vec3 d = kNormal * (2 * r.c.radius - overlap);
  bool capped = false;
  for (int s = 1; s <= 400; ++s) {
    const Vec3 torque = r.step(d, w_i);
    const double elastic = k_r * w_i.norm() * r.c.dt * s;
    const double m = torque.norm();
    ASSERT_NEAR(torque.normalized().dot(w_i.normalized()), -1.0, 1e-12);
    if (elastic < cap) {
      ASSERT_NEAR(m, elastic, 1e-10 * elastic) << "step " << s;
    } else {
      capped = true;
      ASSERT_NEAR(m, cap, 1e-12 * cap) << "step " << s;
    }
  }
  EXPECT_TRUE(capped);
}

// The rolling spring turns with the contact: loaded below its cap, then held (no rolling) while
// the normal turns by 1 rad in 1000 steps, it stays in the tangent plane with its magnitude
// (the carry conserves |M|; tolerance: rounding over 1000 rescales).
TEST(RollingResistance, TheSpringTurnsWithTheContactAndKeepsItsMagnitude) {
  RollingContact r;
  const double overlap = 1e-6, distance = 2 * r.c.radius - overlap;
  Vec3 torque;
  for (int s = 0; s < 20; ++s) torque = r.step(kNormal * distance, Vec3(0, 0, 2.0));
  const double loaded = torque.norm();
  ASSERT_LT(loaded, r.cap(overlap));
  const Vec3 axis = Vec3(1, 0, 1).normalized();  // not normal to the spring: it must turn
  for (int s = 1; s <= 1000; ++s) {
    const Vec3 n = Eigen::AngleAxisd(1e-3 * s, axis) * kNormal;
    torque = r.step(n * distance, Vec3::Zero());
    ASSERT_NEAR(torque.norm(), loaded, 1e-12 * loaded) << "step " << s;
    ASSERT_NEAR(torque.dot(n), 0.0, 1e-12 * loaded) << "step " << s;
  }
}

}  // namespace
}  // namespace meniscus::dem
