#pragma once
// Part of pair_sweep.hpp (included at its end): the audited laws' path, one pair at a time
// through the one-pair evaluator (pair_force.hpp), with one output per pair and a gather per
// grain on several threads.
#include "pair_sweep.hpp"

namespace meniscus::dem {

// The pairs of one chunk through the one-pair evaluator (the audited laws).
template <EffectSet E>
template <bool kDirect>
inline void PairSweep<E>::scalar_chunk(std::size_t c) {
  PairTally tally;
  PairOutput<E> local;
  const std::size_t end = chunk_end(c, grains_.size());
  for (std::size_t i = c * kChunk; i < end; ++i) {
    const Vec3 r_i = grains_.position[i];
    const Vec3 u_i = grains_.velocity[i];
    const Vec3 w_i = grains_.angular_velocity[i];
    const double radius_i = grains_.radius[i], mass_i = grains_.mass[i];
    // Grain i's sums so far (the pairs of earlier rows), carried in registers along its row.
    [[maybe_unused]] Vec3 force_i, bridges_i, lever_i, couple_i;
    if constexpr (kDirect) {
      force_i = grains_.force[i];
      lever_i = lever_[i];
      if constexpr (kHasCouple<E>) couple_i = couple_[i];
      if constexpr (kHoldsApart<E>) bridges_i = bridge_force_[i];
    }
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbor[k];
      const Vec3 d = box_.minimum_image(r_i - grains_.position[j]);
      // Computed only for interacting pairs. The explicit Vec3 return type matters: with a
      // deduced one the lambda would return an Eigen expression over a dead temporary.
      const auto v_rel = [&]() -> Vec3 {
        return u_i - grains_.velocity[j] + box_.affine_velocity(d);
      };
      PairOutput<E>& out = kDirect ? local : output_[k];
      const Interaction interaction =
          evaluate_pair<E>(constants_, {radius_i, grains_.radius[j], mass_i, grains_.mass[j]}, d,
                           v_rel, w_i, grains_.angular_velocity[j], history_[k], out, tally);
      if constexpr (!kDirect && kHoldsApart<E>)
        bridged_output_[k] = interaction == Interaction::kBridge;
      if constexpr (kDirect && kHoldsApart<E>) {
        if (interaction == Interaction::kBridge) {
          bridges_i += out.force;  // a bridge apart has no n x F_t and no couple
          bridge_force_[j] -= out.force;
          continue;
        }
      }
      if (kDirect && interaction == Interaction::kContact) {
        // One thread: Newton's third law applied at once, in the same order as the gather.
        force_i += out.force;
        grains_.force[j] -= out.force;
        lever_i += out.normal_cross_tangential;
        lever_[j] += out.normal_cross_tangential;
        for_each_couple(out, [&](const Vec3& m) {
          couple_i += m;
          couple_[j] -= m;
        });
      }
    }
    if constexpr (kDirect) {
      grains_.force[i] = force_i;
      lever_[i] = lever_i;
      if constexpr (kHasCouple<E>) couple_[i] = couple_i;
      if constexpr (kHoldsApart<E>) bridge_force_[i] = bridges_i;
    }
  }
  tallies_[c] = tally;
}

// The forces and torques of one chunk of grains from the pair outputs (several threads).
template <EffectSet E>
template <class Close>
inline void PairSweep<E>::gather_chunk(std::size_t c, bool closing, Close&& close) {
  // The pairs where the grain is second from earlier rows, its own row, then those from later
  // rows (pairs across the sliding boundary): the direct loop's order.
  const std::size_t end = chunk_end(c, grains_.size());
  for (std::size_t i = c * kChunk; i < end; ++i) {
    Vec3 f = Vec3::Zero(), bridges = Vec3::Zero(), arm = Vec3::Zero(), roll = Vec3::Zero();
    // The contacts' and the bridges' sums apart, as the direct loop makes them.
    const auto sum_of = [&](std::uint32_t k) MENISCUS_INLINE -> Vec3& {
      if constexpr (kHoldsApart<E>) return bridged_output_[k] ? bridges : f;
      return f;
    };
    auto incoming = [&](std::uint32_t k) {
      sum_of(k) -= output_[k].force;
      arm += output_[k].normal_cross_tangential;
      for_each_couple(output_[k], [&](const Vec3& m) { roll -= m; });
    };
    std::uint32_t q = list_.incoming_start[i];
    const std::uint32_t q_end = list_.incoming_start[i + 1];
    for (; q < q_end && list_.incoming_pair[q] < list_.row_start[i]; ++q)
      incoming(list_.incoming_pair[q]);
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      sum_of(k) += output_[k].force;
      arm += output_[k].normal_cross_tangential;
      for_each_couple(output_[k], [&](const Vec3& m) { roll += m; });
    }
    for (; q < q_end; ++q) incoming(list_.incoming_pair[q]);
    grains_.force[i] = f;
    if constexpr (kHoldsApart<E>) grains_.force[i] += bridges;
    grains_.torque[i] = -grains_.radius[i] * arm + roll;
  }
  if (closing) close(c);
}

}  // namespace meniscus::dem
