#pragma once
// The foreign pairs of a team of threads that own consecutive ranges of grains: the pairs in
// other threads' rows whose second grain a thread owns. The thread evaluates them a second time,
// with its own copy of their springs, so that it sums the forces on its own grains as one thread
// does, in pair order, and no pair output crosses between the cores.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "chunks.hpp"
#include "meniscus/dem/neighbor_list.hpp"
#include "pair_state.hpp"
#include "work_split.hpp"

namespace meniscus::dem {

struct ForeignPair {
  std::uint32_t pair, row;
};

// One thread's foreign pairs: rows below its range (summed before its own rows) and above it
// (after), ascending, each with its copy of the spring.
template <EffectSet E>
struct ForeignPairs {
  std::vector<ForeignPair> below, above;
  std::vector<PairHistory<E>> below_history, above_history;
};

// Every part's foreign pairs under `split`, from one pass over the rows in order: each part's
// lists come out ascending in the pair index.
template <EffectSet E>
std::vector<ForeignPairs<E>> find_foreign_pairs(const WorkSplit& split, const PairList& list,
                                                const std::vector<PairHistory<E>>& history) {
  std::vector<ForeignPairs<E>> foreign(split.parts());
  std::vector<std::uint32_t> part_of_chunk(chunk_count(list.grains()));
  for (std::uint32_t t = 0; t < split.parts(); ++t)
    std::fill(part_of_chunk.begin() + split.begin(t), part_of_chunk.begin() + split.end(t), t);
  for (std::uint32_t i = 0; i < list.grains(); ++i) {
    const std::uint32_t row_part = part_of_chunk[i / kChunk];
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
      const std::uint32_t part = part_of_chunk[list.neighbor[k] / kChunk];
      if (part == row_part) continue;
      ForeignPairs<E>& f = foreign[part];
      (row_part < part ? f.below : f.above).push_back({k, i});
      (row_part < part ? f.below_history : f.above_history).push_back(history[k]);
    }
  }
  return foreign;
}

}  // namespace meniscus::dem
