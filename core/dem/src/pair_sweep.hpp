#pragma once
// Force assembly: the pair loop over the half Verlet list, chunk by chunk. On one thread
// (kDirect) Newton's third law is applied as each pair is met. On several threads each thread
// sums its own grains directly (team_schedule.hpp); the energy audit's laws write one output
// slot per pair instead, which a gather then sums per grain in list order. Either way a grain's
// force is the sum of its touching pairs' forces in pair order plus that of its bridges apart in
// pair order, and the stress likewise: the same bits for any thread count. (Summing the bridges
// apart lets their batch apply its results on its own, without a merge into the contacts' order.)
// The pairs are evaluated in batches (contact_batch.hpp), dry or wet; the energy audit, a
// diagnostic that books each pair's losses, keeps the one-pair evaluator (pair_force.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "chunks.hpp"
#include "contact_batch.hpp"
#include "foreign_pairs.hpp"
#include "list_upkeep.hpp"
#include "pair_force.hpp"
#include "pair_screen.hpp"

namespace meniscus::dem {

PairConstants make_pair_constants(const EngineParams& params);

// Every law but the audited ones goes through the batches. The chunk functions are inlined into
// the step's loops, as they were when they were the engine's members.
template <EffectSet E>
inline constexpr bool kBatchedLaw = !E.energy_audit;

template <EffectSet E>
class PairSweep {
 public:
  static constexpr bool kBatched = kBatchedLaw<E>;

  // Reads and writes the grains, the box and the list (with its histories) it is given.
  PairSweep(const EngineParams& params, Particles& grains, const ShearBox& box,
            ListUpkeep<E>& upkeep)
      : constants_(make_pair_constants(params)),
        grains_(grains),
        box_(box),
        list_(upkeep.list()),
        history_(upkeep.history()) {
    constants_.dt = params.integration.timestep_s;
    size_sums();
    tallies_.assign(chunk_count(grains_.size()), PairTally{});
  }
  PairSweep(const PairSweep&) = delete;
  PairSweep& operator=(const PairSweep&) = delete;

  const PairConstants& constants() const { return constants_; }
  // Per chunk: the sums of its pairs in the last sweep.
  const std::vector<PairTally>& tallies() const { return tallies_; }
  // The per-pair outputs follow the list (several threads, the effects).
  void size_outputs() {
    output_.assign(list_.pairs(), PairOutput<E>{});
    if constexpr (kHoldsApart<E>) bridged_output_.assign(list_.pairs(), 0);
  }
  // The per-grain lever and couple sums (for the current grain count).
  void size_sums() {
    lever_.assign(grains_.size(), Vec3::Zero());
    if constexpr (kHasCouple<E>) couple_.assign(grains_.size(), Vec3::Zero());
    if constexpr (kHoldsApart<E>) bridge_force_.assign(grains_.size(), Vec3::Zero());
  }

  // One thread: the pair loop with Newton's third law at once, then the torques; with `closing`,
  // each chunk's closing half kick close(c) follows (the kick of a grain needs only its own
  // force).
  template <class Close>
  void direct_forces(bool closing, Close&& close) {
    clear_sums(0, grains_.size());
    const std::size_t chunks = chunk_count(grains_.size());
    for (std::size_t c = 0; c < chunks; ++c) evaluate_chunk<true>(c);
    torques_and_close(0, chunks, closing, close);
  }

  // Zeroes the force, lever and couple sums of grains [first, last).
  void clear_sums(std::size_t first, std::size_t last) {
    std::fill(grains_.force.begin() + first, grains_.force.begin() + last, Vec3::Zero());
    std::fill(lever_.begin() + first, lever_.begin() + last, Vec3::Zero());
    if constexpr (kHasCouple<E>)
      std::fill(couple_.begin() + first, couple_.begin() + last, Vec3::Zero());
    if constexpr (kHoldsApart<E>)
      std::fill(bridge_force_.begin() + first, bridge_force_.begin() + last, Vec3::Zero());
  }

  // The forces (the contacts' and the bridges' sums) and torques of chunks [first_chunk,
  // last_chunk) from their sums, then (closing) their kicks.
  template <class Close>
  void torques_and_close(std::size_t first_chunk, std::size_t last_chunk, bool closing,
                         Close&& close) {
    for (std::size_t c = first_chunk; c < last_chunk; ++c) {
      const std::size_t end = chunk_end(c, grains_.size());
      for (std::size_t i = c * kChunk; i < end; ++i) {
        Vec3 roll = Vec3::Zero();
        if constexpr (kHasCouple<E>) roll = couple_[i];
        grains_.torque[i] = -grains_.radius[i] * lever_[i] + roll;
        if constexpr (kHoldsApart<E>) grains_.force[i] += bridge_force_[i];
      }
      if (closing) close(c);
    }
  }

  // Several threads: the forces and torques of one chunk of grains from the pair outputs, in the
  // order the direct loop meets them (the same bits), then (closing) the chunk's closing kick.
  template <class Close>
  void gather_chunk(std::size_t c, bool closing, Close&& close);

  // The pairs of one chunk, in batches or (the audit) one by one. kDirect: Newton's third law at
  // once, else one output per pair.
  template <bool kDirect>
  void evaluate_chunk(std::size_t c) {
    if constexpr (kBatched) {
      static_assert(kDirect, "a batched law's team sums its own grains (own_forces)");
      batched_chunk(c);
    } else {
      scalar_chunk<kDirect>(c);
    }
  }

  // Newton's third law at once, to second grains in [own_begin, own_end) only.
  [[gnu::always_inline]] void batched_chunk(std::size_t c, std::uint32_t own_begin = 0,
                                            std::uint32_t own_end = UINT32_MAX);

  // The forces of foreign pairs on their second grains (a thread's own), through the batches
  // with the thread's copy of their springs; their stress is the row owner's to count.
  void second_grain_forces(const std::vector<ForeignPair>& pairs,
                           std::vector<PairHistory<E>>& springs);

 private:
  template <bool kDirect>
  [[gnu::always_inline]] void scalar_chunk(std::size_t c);
  // Pair (i, j) at separation d (r_i - r_j, nearest image) for a batch, as pair index `pair`
  // (of its spring), and its motion u_i - u_j + G d.
  [[gnu::always_inline]] PairBatchInput batch_input(std::uint32_t pair, std::uint32_t i,
                                                    std::uint32_t j, const Vec3& d) const {
    return {pair, i, j, d, grains_.radius[i], grains_.radius[j], grains_.mass[i], grains_.mass[j]};
  }
  [[gnu::always_inline]] Vec3 relative_motion(std::uint32_t i, std::uint32_t j,
                                              const Vec3& d) const {
    return grains_.velocity[i] - grains_.velocity[j] + box_.affine_velocity(d);
  }
  // A batch's results summed in pair order, its springs in `springs` at each pair's index. A
  // thread's own rows (kForeign false): the row's grain and a second grain in [own_begin,
  // own_end), the stress in `tally`. Foreign pairs: the second grain alone, whose owner the
  // thread is (their stress is the row owner's to count).
  template <bool kForeign>
  [[gnu::always_inline]] void flush_contacts(ContactBatch<E>& contacts,
                                             std::vector<PairHistory<E>>& springs, PairTally& tally,
                                             std::uint32_t own_begin, std::uint32_t own_end);
  template <bool kForeign>
  [[gnu::always_inline]] void flush_bridges(BridgeBatch<E>& bridges,
                                            std::vector<PairHistory<E>>& springs, PairTally& tally,
                                            std::uint32_t own_begin, std::uint32_t own_end);

  PairConstants constants_;
  Particles& grains_;
  const ShearBox& box_;
  const PairList& list_;
  std::vector<PairHistory<E>>& history_;
  std::vector<PairOutput<E>> output_;         // threads > 1, the audited laws
  std::vector<std::uint8_t> bridged_output_;  // whether output k is a bridge's (with output_)
  std::vector<PairTally> tallies_;            // per chunk
  std::vector<Vec3> lever_;                   // sum of n x F_t per grain (direct loop)
  std::vector<Vec3> couple_;                  // the effects' couples per grain (direct loop)
  std::vector<Vec3> bridge_force_;            // the bridges' forces per grain (direct loop)
};

// The pairs of one chunk: the ones apart settled at once, the touching ones and the bridges
// apart gathered into a batch of each kind, whose results are applied in pair order. The listed
// pairs are screened in blocks and split into touching, bridged and idle ones without a branch
// per pair (pair_screen.hpp).
template <EffectSet E>
inline void PairSweep<E>::batched_chunk(std::size_t c, std::uint32_t own_begin,
                                        std::uint32_t own_end) {
  PairTally tally;
  PairBatches<E> batches;
  PairScreen screen;
  // The block's pair at position q: its index, grains and separation, for a batch.
  const auto input = [&](std::size_t q, const Vec3& d) MENISCUS_INLINE {
    return batch_input(screen.first_pair + static_cast<std::uint32_t>(q), screen.row[q],
                       list_.neighbor[screen.first_pair + q], d);
  };
  const auto motion = [&](std::size_t q, const Vec3& d) MENISCUS_INLINE {
    return relative_motion(screen.row[q], list_.neighbor[screen.first_pair + q], d);
  };

  const std::size_t end = chunk_end(c, grains_.size());
  auto row = static_cast<std::uint32_t>(c * kChunk);
  const std::uint32_t last = list_.row_start[end];
  for (std::uint32_t first = list_.row_start[row]; first < last; first += PairScreen::kCapacity) {
    while (list_.row_start[row + 1] <= first) ++row;  // the row of pair `first`
    screen.measure(list_, grains_, box_, first,
                   std::min<std::uint32_t>(first + PairScreen::kCapacity, last), row);
    if constexpr (kHoldsApart<E>) {
      screen.split([&](std::uint32_t k) MENISCUS_INLINE { return held_apart<E>(history_[k]); });
    } else {
      screen.split();
    }
    for (std::size_t n = 0; n < screen.touching_count; ++n) {
      const std::size_t q = screen.touching_at[n];
      const Vec3 d = screen.separation(q);
      const PairBatchInput pair = input(q, d);
      batches.contacts.add(pair, motion(q, d), grains_.angular_velocity[pair.row],
                           grains_.angular_velocity[pair.col], history_[pair.pair]);
      if (batches.contacts.full())
        flush_contacts<false>(batches.contacts, history_, tally, own_begin, own_end);
    }
    if constexpr (kHoldsApart<E>) {
      for (std::size_t n = 0; n < screen.held_count; ++n) {
        const std::size_t q = screen.held_at[n];
        const Vec3 d = screen.separation(q);
        batches.bridges.add(input(q, d), [&]() MENISCUS_INLINE { return motion(q, d); });
        if (batches.bridges.full())
          flush_bridges<false>(batches.bridges, history_, tally, own_begin, own_end);
      }
    }
    for (std::size_t n = 0; n < screen.idle_count; ++n)
      history_[first + screen.idle_at[n]].forget_contact();
  }
  flush_contacts<false>(batches.contacts, history_, tally, own_begin, own_end);
  if constexpr (kHoldsApart<E>)
    flush_bridges<false>(batches.bridges, history_, tally, own_begin, own_end);
  tallies_[c] = tally;
}

// A batch of touching pairs: evaluated, then each pair's history kept and its force, n x F_t and
// couples summed, in pair order.
template <EffectSet E>
template <bool kForeign>
inline void PairSweep<E>::flush_contacts(ContactBatch<E>& contacts,
                                         std::vector<PairHistory<E>>& springs, PairTally& tally,
                                         std::uint32_t own_begin, std::uint32_t own_end) {
  contacts.evaluate(constants_);
  PairOutput<E> out;
  for (std::size_t m = 0; m < contacts.size; ++m) {
    const std::uint32_t i = contacts.row[m], j = contacts.col[m];
    contacts.finish(m, constants_, springs[contacts.pair[m]], out);
    if constexpr (!kForeign) {
      tally.add_contact(out.force, contacts.separation(m), contacts.overlap[m],
                        contacts.radius_i[m], contacts.radius_j[m]);
      grains_.force[i] += out.force;
      lever_[i] += out.normal_cross_tangential;
      for_each_couple(out, [&](const Vec3& couple) MENISCUS_INLINE { couple_[i] += couple; });
    }
    if (kForeign || (j >= own_begin && j < own_end)) {
      grains_.force[j] -= out.force;
      lever_[j] += out.normal_cross_tangential;
      for_each_couple(out, [&](const Vec3& couple) MENISCUS_INLINE { couple_[j] -= couple; });
    }
  }
  contacts.size = 0;
}

// A batch of bridges apart: evaluated, then each pair's history kept and its force (central: no
// n x F_t, no couple) summed apart from the contacts', in pair order.
template <EffectSet E>
template <bool kForeign>
inline void PairSweep<E>::flush_bridges(BridgeBatch<E>& bridges,
                                        std::vector<PairHistory<E>>& springs, PairTally& tally,
                                        std::uint32_t own_begin, std::uint32_t own_end) {
  bridges.evaluate(constants_);
  for (std::size_t b = 0; b < bridges.size; ++b) {
    const std::uint32_t i = bridges.row[b], j = bridges.col[b];
    if (!bridges.finish(b, springs[bridges.pair[b]])) continue;  // ruptured
    const Vec3 f = bridges.force(b);
    if constexpr (!kForeign) {
      tally.add_bridge(f, bridges.separation(b));
      bridge_force_[i] += f;
    }
    if (kForeign || (j >= own_begin && j < own_end)) bridge_force_[j] -= f;
  }
  bridges.size = 0;
}

// Foreign pairs through the batches as the rows' owner evaluates them (the same screening: the
// nearest image, touching, held by a bridge or idle), each batch's pair index that of its spring.
template <EffectSet E>
void PairSweep<E>::second_grain_forces(const std::vector<ForeignPair>& pairs,
                                       std::vector<PairHistory<E>>& springs) {
  PairTally ignored;
  PairBatches<E> batches;
  const auto count = static_cast<std::uint32_t>(pairs.size());
  for (std::uint32_t m = 0; m < count; ++m) {
    const std::uint32_t i = pairs[m].row, j = list_.neighbor[pairs[m].pair];
    const Vec3 d = box_.minimum_image(grains_.position[i] - grains_.position[j]);
    const double contact = grains_.radius[i] + grains_.radius[j];
    const PairBatchInput pair = batch_input(m, i, j, d);
    const auto motion = [&]() MENISCUS_INLINE { return relative_motion(i, j, d); };
    if (d.squaredNorm() < contact * contact) {
      batches.contacts.add(pair, motion(), grains_.angular_velocity[i], grains_.angular_velocity[j],
                           springs[m]);
      if (batches.contacts.full()) flush_contacts<true>(batches.contacts, springs, ignored, 0, 0);
      continue;
    }
    if constexpr (kHoldsApart<E>) {
      if (held_apart<E>(springs[m])) {
        batches.bridges.add(pair, motion);
        if (batches.bridges.full()) flush_bridges<true>(batches.bridges, springs, ignored, 0, 0);
        continue;
      }
    }
    springs[m].forget_contact();
  }
  flush_contacts<true>(batches.contacts, springs, ignored, 0, 0);
  if constexpr (kHoldsApart<E>) flush_bridges<true>(batches.bridges, springs, ignored, 0, 0);
}

}  // namespace meniscus::dem

#include "pair_sweep_audited.hpp"  // the audited laws' one-pair path
