#pragma once
// The pair law over batches of pairs stored by component, so that the compiler evaluates several
// pairs per vector instruction: ContactBatch holds touching pairs (Hertz, damping, incremental
// Mindlin with the Coulomb cap, the effects' contact terms), BridgeBatch the bonded pairs that
// are apart (the effects' apart terms: the capillary bridge and its rupture, the viscous bridge).
// Branches become selects; every operation is the one evaluate_pair does, in the same order and
// without contraction, so both give the same bits (tests/unit/dem/contact_batch_test.cpp). What
// is not arithmetic on a lane (a bridge formed or lost) follows in finish(), pair by pair.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "pair_force.hpp"

// A build for a target without AVX2 (a generic x86-64 binary) carries the batch kernels for
// three instruction sets and the loader picks the best one the machine has (GCC's function
// multi-versioning); a build for a given machine compiles them once, for it. The kernels have
// the same bits on every path: no contraction, and IEEE square roots and divisions.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define MENISCUS_BATCH_KERNEL \
  [[gnu::target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4"), gnu::noinline]]
#else
#define MENISCUS_BATCH_KERNEL
#endif

namespace meniscus::dem {

inline constexpr std::size_t kBatchCapacity = 64;
using BatchColumn = std::array<double, kBatchCapacity>;
using BatchIndex = std::array<std::uint32_t, kBatchCapacity>;

// One vector into entry m of three component arrays, and back.
inline void store(BatchColumn& x, BatchColumn& y, BatchColumn& z, std::size_t m, const Vec3& v) {
  x[m] = v.x();
  y[m] = v.y();
  z[m] = v.z();
}
inline Vec3 load(const BatchColumn& x, const BatchColumn& y, const BatchColumn& z, std::size_t m) {
  return {x[m], y[m], z[m]};
}

// The grains of a pair as the pair loop hands them over: d = r_i - r_j (nearest image). Their
// motion, v = u_i - u_j + G d, is handed over apart: a bridge of a law without a viscous term
// does not need it.
struct PairBatchInput {
  std::uint32_t pair, row, col;  // pair index k, grains i and j
  const Vec3& d;
  double radius_i, radius_j, mass_i, mass_j;
};

// The relative velocities of the centres of a batch's pairs.
struct MotionColumns {
  BatchColumn vx, vy, vz;

  // Pair m's normal relative velocity, along (n_x, n_y, n_z).
  [[gnu::always_inline]] double normal_velocity(std::size_t m, double n_x, double n_y,
                                                double n_z) const {
    return vx[m] * n_x + vy[m] * n_y + vz[m] * n_z;
  }
};
struct NoMotion {};

// What both batches store of a pair, and their result: the force on i.
struct PairColumns {
  std::size_t size = 0;
  BatchIndex pair, row, col;
  BatchColumn dx, dy, dz, radius_i, radius_j, mass_i, mass_j;
  BatchColumn fx, fy, fz;

  bool full() const { return size == kBatchCapacity; }
  [[gnu::always_inline]] std::size_t add(const PairBatchInput& p) {
    const std::size_t m = size++;
    pair[m] = p.pair;
    row[m] = p.row;
    col[m] = p.col;
    store(dx, dy, dz, m, p.d);
    radius_i[m] = p.radius_i;
    radius_j[m] = p.radius_j;
    mass_i[m] = p.mass_i;
    mass_j[m] = p.mass_j;
    return m;
  }
  Vec3 separation(std::size_t m) const { return load(dx, dy, dz, m); }
  Vec3 force(std::size_t m) const { return load(fx, fy, fz, m); }

  // Pair m's unit normal (from j to i), surface gap (negative in contact), effective radius
  // R* = R_i R_j / (R_i + R_j) and mass m* = m_i m_j / (m_i + m_j) (one division for both):
  // what every kernel starts from.
  struct Geometry {
    double n_x, n_y, n_z, gap, radius, mass;
  };
  [[gnu::always_inline]] Geometry geometry(std::size_t m) const {
    const double ddx = dx[m], ddy = dy[m], ddz = dz[m];
    const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
    const double contact = radius_i[m] + radius_j[m];
    const double dist = std::sqrt(r2);
    const double inverse_dist = 1.0 / dist;
    const double n_x = ddx * inverse_dist, n_y = ddy * inverse_dist, n_z = ddz * inverse_dist;
    const double mass_sum = mass_i[m] + mass_j[m];
    const double inverse = 1.0 / (contact * mass_sum);
    return {n_x,
            n_y,
            n_z,
            dist - contact,
            radius_i[m] * radius_j[m] * mass_sum * inverse,
            mass_i[m] * mass_j[m] * contact * inverse};
  }
};

// The couples' lanes of a law with couples (an empty member otherwise): what the couples' loop
// reads beyond the contact's columns (k_t is `stiffness`, R* `r_star`), and each lane's history
// and output of the effects, by effect slot.
template <EffectSet E>
struct CoupleLanes {
  BatchColumn w_x, w_y, w_z;         // w_i - w_j
  BatchColumn n_x, n_y, n_z, hertz;  // from the contact law's loop
  std::array<EffectSlots<HistorySlot, E>, kBatchCapacity> history;
  std::array<EffectSlots<OutputSlot, E>, kBatchCapacity> output;

  template <class Fx>
  [[gnu::always_inline]] auto& history_of(std::size_t m) {
    return slot<Effects::index_of<Fx>()>(history[m]);
  }
  template <class Fx>
  [[gnu::always_inline]] auto& output_of(std::size_t m) {
    return slot<Effects::index_of<Fx>()>(output[m]);
  }
};
struct NoCouples {};

// Touching pairs.
template <EffectSet E>
struct ContactBatch : PairColumns, MotionColumns {
  static constexpr std::size_t kCapacity = kBatchCapacity;
  // R* for the effects' contact terms.
  static constexpr bool kKeepsRadius = !(E == EffectSet{});

  BatchColumn wx, wy, wz;  // r_i w_i + r_j w_j
  // The Mindlin spring: read from the history, updated in place.
  BatchColumn ftx, fty, ftz, stiffness;
  BatchColumn lx, ly, lz, overlap;  // results: n x F_t, the overlap
  BatchColumn r_star;
  [[no_unique_address]] std::conditional_t<kHasCouple<E>, CoupleLanes<E>, NoCouples> couples;

  // Appends a touching pair, its motion v, its angular velocities w_i and w_j, and its history.
  [[gnu::always_inline]] void add(const PairBatchInput& p, const Vec3& v, const Vec3& w_i,
                                  const Vec3& w_j, const PairHistory<E>& h) {
    const std::size_t m = PairColumns::add(p);
    store(vx, vy, vz, m, v);
    store(wx, wy, wz, m, p.radius_i * w_i + p.radius_j * w_j);
    store(ftx, fty, ftz, m, h.tangential_force);
    stiffness[m] = h.tangential_stiffness;
    if constexpr (kHasCouple<E>) {
      store(couples.w_x, couples.w_y, couples.w_z, m, w_i - w_j);
      for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
        if constexpr (HasContactCouple<Fx>)
          couples.template history_of<Fx>(m) = h.template of<Fx>();
      });
    }
  }

  MENISCUS_BATCH_KERNEL void evaluate(const PairConstants& k) {
    const double two_e = 2.0 * k.effective_modulus;
    const std::size_t count = size;
#pragma omp simd
    for (std::size_t m = 0; m < count; ++m) {
      const auto [n_x, n_y, n_z, gap, radius, m_star] = geometry(m);
      const double v_n = normal_velocity(m, n_x, n_y, n_z);
      const double rvx = vx[m], rvy = vy[m], rvz = vz[m];
      const double depth = -gap;
      const double k_n = two_e * std::sqrt(radius * depth);
      const double hertz = (2.0 / 3.0) * k_n * depth;
      const double damping = k.two_zeta * std::sqrt(m_star * k_n);
      double f_normal = hertz - damping * v_n;
      // An init-capture: clang before 16 cannot capture a structured binding.
      for_each_effect_of<E>([&, radius = radius]<class Fx>() MENISCUS_INLINE {
        if constexpr (HasContactNormal<Fx>) Fx::contact_normal(k, radius, f_normal);
      });

      // v_contact = v_rel - (r_i w_i + r_j w_j) x n; v_t its part in the tangent plane.
      const double sx = wx[m], sy = wy[m], sz = wz[m];
      const double cx = rvx - (sy * n_z - sz * n_y);
      const double cy = rvy - (sz * n_x - sx * n_z);
      const double cz = rvz - (sx * n_y - sy * n_x);
      const double c_n = cx * n_x + cy * n_y + cz * n_z;
      const double tx = cx - n_x * c_n, ty = cy - n_y * c_n, tz = cz - n_z * c_n;

      double fx_t = ftx[m], fy_t = fty[m], fz_t = ftz[m];
      carry_onto_plane(fx_t, fy_t, fz_t, n_x, n_y, n_z);

      const double k_t = k.tangential_ratio * k_n;
      const double previous = stiffness[m];
      const double soften = k_t < previous ? k_t / previous : 1.0;
      fx_t *= soften;
      fy_t *= soften;
      fz_t *= soften;
      stiffness[m] = k_t;
      const double spring = k_t * k.dt;
      fx_t -= spring * tx;
      fy_t -= spring * ty;
      fz_t -= spring * tz;
      const double cap = k.friction * hertz;
      const double f_t2 = fx_t * fx_t + fy_t * fy_t + fz_t * fz_t;
      const double slide = f_t2 > cap * cap ? cap / std::sqrt(f_t2) : 1.0;
      fx_t *= slide;
      fy_t *= slide;
      fz_t *= slide;
      ftx[m] = fx_t;
      fty[m] = fy_t;
      ftz[m] = fz_t;

      fx[m] = f_normal * n_x + fx_t;
      fy[m] = f_normal * n_y + fy_t;
      fz[m] = f_normal * n_z + fz_t;
      lx[m] = n_y * fz_t - n_z * fy_t;
      ly[m] = n_z * fx_t - n_x * fz_t;
      lz[m] = n_x * fy_t - n_y * fx_t;
      overlap[m] = depth;
      if constexpr (kKeepsRadius) r_star[m] = radius;
      if constexpr (kHasCouple<E>) {
        couples.n_x[m] = n_x;
        couples.n_y[m] = n_y;
        couples.n_z[m] = n_z;
        couples.hertz[m] = hertz;
      }
    }
    // The couples in a loop of their own: in the contact law's loop their terms would keep more
    // values live than AVX2's sixteen vector registers hold (rolling +2-3 % on an x86-64-v3
    // build, the same natively). Plain stores above: a Vec3 built on a lane stops the
    // vectorisation.
    if constexpr (kHasCouple<E>) {
#pragma omp simd
      for (std::size_t m = 0; m < count; ++m) {
        const ContactCoupleInput in{couples.n_x[m], couples.n_y[m], couples.n_z[m],
                                    couples.w_x[m], couples.w_y[m], couples.w_z[m],
                                    stiffness[m],   r_star[m],      couples.hertz[m]};
        for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
          if constexpr (HasContactCouple<Fx>)
            Fx::contact_couple(k, in, couples.template history_of<Fx>(m),
                               couples.template output_of<Fx>(m));
        });
      }
    }
  }

  // After evaluate(): contact m's history and output as evaluate_pair leaves them, with the
  // effects' per-pair terms (a bridge formed, the couples' springs).
  [[gnu::always_inline]] void finish(std::size_t m, const PairConstants& k, PairHistory<E>& h,
                                     PairOutput<E>& out) {
    h.tangential_force = load(ftx, fty, ftz, m);
    h.tangential_stiffness = stiffness[m];
    [[maybe_unused]] double not_audited = 0;
    for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
      if constexpr (Touches<Fx>)
        Fx::template touch<false>(k, r_star[m], -overlap[m], h.template of<Fx>(), not_audited);
    });
    out.force = force(m);
    out.normal_cross_tangential = load(lx, ly, lz, m);
    // Behind kHasCouple: clang before 16 looks `couples` up even in a discarded branch.
    if constexpr (kHasCouple<E>) {
      for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
        if constexpr (HasContactCouple<Fx>) {
          h.template of<Fx>() = couples.template history_of<Fx>(m);
          out.template of<Fx>() = couples.template output_of<Fx>(m);
        }
      });
    }
  }
};

// Bonded pairs apart (0 < gap): the bridge's force, or its rupture beyond its reach.
template <EffectSet E>
struct BridgeBatch : PairColumns {
  static constexpr bool kMotion = kApartNeedsMotion<E>;
  [[no_unique_address]] std::conditional_t<kMotion, MotionColumns, NoMotion> motion;
  std::array<bool, kBatchCapacity> intact;

  // Appends a bridge apart; v, its motion, is read only when an apart term needs it.
  template <class Motion>
  [[gnu::always_inline]] void add(const PairBatchInput& p, Motion&& v) {
    const std::size_t m = PairColumns::add(p);
    if constexpr (kMotion) store(motion.vx, motion.vy, motion.vz, m, v());
  }

  MENISCUS_BATCH_KERNEL void evaluate(const PairConstants& k) {
    const std::size_t count = size;
#pragma omp simd
    for (std::size_t m = 0; m < count; ++m) {
      const auto [n_x, n_y, n_z, gap, r_star, m_star] = geometry(m);
      double v_n = 0;
      if constexpr (kMotion) v_n = motion.normal_velocity(m, n_x, n_y, n_z);
      const ApartForce f = apart_force<E>(k, r_star, m_star, gap, v_n);
      fx[m] = f.normal * n_x;
      fy[m] = f.normal * n_y;
      fz[m] = f.normal * n_z;
      intact[m] = f.intact;
    }
  }

  // After evaluate(): pair m's history as evaluate_pair leaves it; false when the bridge
  // ruptured (the pair no longer interacts). Its output is force(m) alone (no tangential force,
  // no couple).
  [[gnu::always_inline]] bool finish(std::size_t m, PairHistory<E>& h) {
    if (!intact[m]) {
      h = PairHistory<E>{};
      return false;
    }
    h.tangential_force.setZero();
    h.tangential_stiffness = 0;
    for_each_effect_of<E>([&]<class Fx>() MENISCUS_INLINE {
      if constexpr (LosesContact<Fx>) Fx::lose_contact(h.template of<Fx>());
    });
    return true;
  }
};

// A law without bridges has no BridgeBatch.
struct NoBridges {};

// The two batches of a chunk of the pair loop.
template <EffectSet E>
struct PairBatches {
  ContactBatch<E> contacts;
  [[no_unique_address]] std::conditional_t<kHoldsApart<E>, BridgeBatch<E>, NoBridges> bridges;
};

}  // namespace meniscus::dem
