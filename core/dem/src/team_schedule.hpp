#pragma once
// How a team of threads shares a step: each thread owns one range of chunks of grains and their
// rows in every phase (the drift, the pair loop, the gather or the closing kicks), so that its
// grains' cache lines stay in its core. The ranges follow the measured times (work_split.hpp).
// Each thread sums its own grains as one thread does, in pair order, from the pairs of its rows
// and from its foreign pairs (foreign_pairs.hpp); the audited laws write one output per pair and
// gather per grain in list order. The same bits as one thread either way.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cache_lines.hpp"
#include "chunks.hpp"
#include "foreign_pairs.hpp"
#include "list_upkeep.hpp"
#include "pair_sweep.hpp"
#include "work_split.hpp"

namespace meniscus::dem {

template <EffectSet E>
class TeamSchedule {
 public:
  static constexpr std::uint64_t kRebalanceSteps = 32;  // see after_step

  TeamSchedule(int threads, Particles& grains, PairSweep<E>& sweep, ListUpkeep<E>& upkeep)
      : threads_(threads), grains_(grains), sweep_(sweep), upkeep_(upkeep) {}
  TeamSchedule(const TeamSchedule&) = delete;
  TeamSchedule& operator=(const TeamSchedule&) = delete;

  // The split starts from equal pairs, then follows the measured times; the foreign pairs (batched
  // laws) or the per-pair outputs (the audit) follow the list.
  void after_list_changed() {
    if (threads_ == 1) return;
    if (split_.parts() == 0)
      split_ = WorkSplit(split_chunks_by_pairs(upkeep_.list().row_start, kChunk, threads_));
    if constexpr (PairSweep<E>::kBatched) {
      find_foreign();
    } else {
      sweep_.size_outputs();
    }
  }

  // This thread's parts of the split (parts me, me + team, ...): fn(chunk) over each, the time
  // added to the part's (the results do not depend on the bounds).
  template <class ChunkFn>
  void run_share(std::size_t me, std::size_t team, ChunkFn&& fn) {
    for (std::size_t p = me; p < split_.parts(); p += team) {
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t c = split_.begin(p); c < split_.end(p); ++c) fn(c);
      split_.record(
          p, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }

  // Before a phase that writes `values` (arrays over the grains) of this thread's grains: the
  // lines of its chunks that another thread read in the pair loop claimed at once
  // (cache_lines.hpp). A batched team's drift and closing kick write the positions and the
  // velocities of the grains along the split's borders, about a third of them at N = 4000.
  template <class... Values>
  void claim_shared(std::size_t me, std::vector<Values>&... values) {
    if constexpr (PairSweep<E>::kBatched) {
      if (shared_chunks_.size() <= me) return;
      const std::size_t n = grains_.size();
      for (std::uint32_t c : shared_chunks_[me]) {
        const std::size_t first = c * kChunk, count = chunk_end(c, n) - first;
        (claim_cache_lines(values.data() + first, count), ...);
      }
    }
  }

  // This thread's share of the forces and torques, with a barrier inside; with `closing`, its
  // grains' closing kicks close(c) (called by every thread of a team, inside a parallel region).
  template <class Close>
  void forces_on_team(std::size_t me, std::size_t team, bool closing, Close&& close) {
    if constexpr (PairSweep<E>::kBatched) {
      own_forces(me);
#pragma omp barrier
      own_close(me, closing, close);
    } else {
      run_share(me, team, [this](std::size_t c) { sweep_.template evaluate_chunk<false>(c); });
#pragma omp barrier
      run_share(me, team,
                [this, closing, &close](std::size_t c) { sweep_.gather_chunk(c, closing, close); });
    }
  }

  // The serial end of a team's step `step`: the bounds follow the times. A moved bound changes
  // the foreign pairs (a scan of the list): a batched team rebalances on the times of
  // kRebalanceSteps steps at once.
  void after_step(std::uint64_t step) {
    if constexpr (PairSweep<E>::kBatched) {
      if (step % kRebalanceSteps == 0 && split_.rebalance()) find_foreign();
    } else {
      split_.rebalance();
    }
  }

 private:
  void find_foreign() {
    foreign_ = find_foreign_pairs<E>(split_, upkeep_.list(), upkeep_.history());
    find_shared_chunks();
  }

  // Per part, its chunks with grains that another thread reads in the pair loop: both grains of
  // every foreign pair (its row's owner evaluates it, and the part of its second grain its copy).
  void find_shared_chunks() {
    const PairList& list = upkeep_.list();
    std::vector<std::uint8_t> shared(chunk_count(list.grains()), 0);
    for (const ForeignPairs<E>& f : foreign_) {
      for (const std::vector<ForeignPair>* pairs : {&f.below, &f.above}) {
        for (const ForeignPair& p : *pairs) {
          shared[p.row / kChunk] = 1;
          shared[list.neighbor[p.pair] / kChunk] = 1;
        }
      }
    }
    shared_chunks_.assign(split_.parts(), {});
    for (std::size_t t = 0; t < split_.parts(); ++t)
      for (std::size_t c = split_.begin(t); c < split_.end(t); ++c)
        if (shared[c]) shared_chunks_[t].push_back(static_cast<std::uint32_t>(c));
  }

  // The forces on this thread's grains, in pair order: the foreign pairs of rows
  // below its range, its own rows, the foreign pairs of rows above. The closing kicks wait for
  // every thread's pairs: a foreign pair reads the other thread's half-step velocities.
  void own_forces(std::size_t me) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = upkeep_.list().grains();
    const std::size_t first_chunk = split_.begin(me), last_chunk = split_.end(me);
    const auto first = static_cast<std::uint32_t>(std::min(n, first_chunk * kChunk));
    const auto last = static_cast<std::uint32_t>(std::min(n, last_chunk * kChunk));
    sweep_.clear_sums(first, last);
    ForeignPairs<E>& foreign = foreign_[me];
    sweep_.second_grain_forces(foreign.below, foreign.below_history);
    for (std::size_t c = first_chunk; c < last_chunk; ++c) sweep_.batched_chunk(c, first, last);
    sweep_.second_grain_forces(foreign.above, foreign.above_history);
    split_.record(me,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }

  template <class Close>
  void own_close(std::size_t me, bool closing, Close&& close) {
    const auto start = std::chrono::steady_clock::now();
    if (closing) claim_shared(me, grains_.velocity, grains_.angular_velocity);
    sweep_.torques_and_close(split_.begin(me), split_.end(me), closing, close);
    split_.record(me,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }

  int threads_;
  Particles& grains_;  // only to claim the shared lines (claim_shared)
  PairSweep<E>& sweep_;
  ListUpkeep<E>& upkeep_;
  // Each thread's chunks of grains (threads > 1), the same in the drift, the pair loop (their
  // rows) and the gather.
  WorkSplit split_;
  std::vector<ForeignPairs<E>> foreign_;                   // per thread (own_forces)
  std::vector<std::vector<std::uint32_t>> shared_chunks_;  // per thread (claim_shared)
};

}  // namespace meniscus::dem
