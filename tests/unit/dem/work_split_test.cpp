// The split of a parallel phase between threads (core/dem/src/work_split.hpp): the starting
// bounds share the pairs, the bounds then move towards the faster thread until the measured times
// balance, and every chunk stays owned by exactly one part.
#include "work_split.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "meniscus/dem/neighbor_list.hpp"

namespace meniscus::dem {
namespace {

// Times of a phase where the chunks of the second half cost 3x those of the first.
std::vector<double> times_of(const WorkSplit& split, std::size_t chunks) {
  std::vector<double> seconds(split.parts(), 0.0);
  for (std::size_t p = 0; p < split.parts(); ++p)
    for (std::size_t c = split.begin(p); c < split.end(p); ++c)
      seconds[p] += c < chunks / 2 ? 1e-6 : 3e-6;
  return seconds;
}

TEST(WorkSplit, BoundsMoveUntilTheMeasuredTimesBalance) {
  const std::size_t chunks = 64;
  WorkSplit split(equal_chunk_bounds(chunks, 2));
  ASSERT_EQ(split.bounds(), (std::vector<std::size_t>{0, 32, 64}));
  for (int step = 0; step < 2000; ++step) {
    const std::vector<double> seconds = times_of(split, chunks);
    for (std::size_t p = 0; p < split.parts(); ++p) split.record(p, seconds[p]);
    split.rebalance();
  }
  // Part 0 holds 32 chunks of cost 1 and b - 32 of cost 3, part 1 the other 64 - b of cost 3:
  // equal at 32 + 3 (b - 32) = 3 (64 - b), b = 42.67, so the bound settles at 42 or 43.
  EXPECT_GE(split.bounds()[1], 42u);
  EXPECT_LE(split.bounds()[1], 43u);
  const std::vector<double> seconds = times_of(split, chunks);
  EXPECT_LT(std::abs(seconds[0] - seconds[1]), 3e-6 + 1e-12);  // within one chunk's time
}

// The phases of a step that share a split add their times: two records of half a step's time
// each move the bounds exactly as one record of the whole.
TEST(WorkSplit, TimesRecordedInOneStepAddUp) {
  const std::size_t chunks = 64;
  WorkSplit once(equal_chunk_bounds(chunks, 2)), twice(equal_chunk_bounds(chunks, 2));
  for (int step = 0; step < 300; ++step) {
    const std::vector<double> seconds = times_of(once, chunks);
    for (std::size_t p = 0; p < once.parts(); ++p) once.record(p, seconds[p]);
    const std::vector<double> parts = times_of(twice, chunks);
    for (std::size_t p = 0; p < twice.parts(); ++p) {
      twice.record(p, 0.5 * parts[p]);  // halves: exact in binary
      twice.record(p, 0.5 * parts[p]);
    }
    once.rebalance();
    twice.rebalance();
    ASSERT_EQ(once.bounds(), twice.bounds()) << "step " << step;
  }
  EXPECT_NE(once.bounds()[1], 32u);  // the bounds did move
}

TEST(WorkSplit, EveryChunkStaysOwnedOnceAndNoPartEmpties) {
  const std::size_t chunks = 10;
  WorkSplit split(equal_chunk_bounds(chunks, 3));
  for (int step = 0; step < 500; ++step) {
    // Part 0 always reports far slower than the others: it must keep at least one chunk.
    split.record(0, 1.0);
    split.record(1, 1e-9);
    split.record(2, 1e-9);
    split.rebalance();
    ASSERT_EQ(split.begin(0), 0u);
    ASSERT_EQ(split.end(2), chunks);
    for (std::size_t p = 0; p < split.parts(); ++p) ASSERT_LT(split.begin(p), split.end(p));
  }
  EXPECT_EQ(split.end(0), 1u);
}

// The threads' shares of the pair loop: every chunk owned once, in order, and each share within
// one chunk's pairs of the ideal one, also when the rows are very uneven (the first rows hold the
// pairs across the periodic boundary).
TEST(WorkSplit, SplitByPairsCoversEveryChunkOnceWithBalancedShares) {
  PairList list;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> short_row(0, 4), long_row(8, 16);
  const std::size_t n = 1000, chunk = 64;
  list.row_start.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t length = i < n / 4 ? long_row(rng) : short_row(rng);
    for (std::uint32_t k = 0; k < length; ++k) list.neighbor.push_back(0);
    list.row_start.push_back(static_cast<std::uint32_t>(list.neighbor.size()));
  }
  const std::size_t chunks = (n + chunk - 1) / chunk;
  auto pairs_in_chunk = [&](std::size_t c) {
    return list.row_start[std::min(n, (c + 1) * chunk)] - list.row_start[c * chunk];
  };
  std::size_t largest_chunk = 0;
  for (std::size_t c = 0; c < chunks; ++c)
    largest_chunk = std::max<std::size_t>(largest_chunk, pairs_in_chunk(c));
  for (int parts : {1, 2, 3, 8}) {
    SCOPED_TRACE(parts);
    const std::vector<std::size_t> bounds = split_chunks_by_pairs(list.row_start, chunk, parts);
    ASSERT_EQ(bounds.size(), static_cast<std::size_t>(parts) + 1);
    EXPECT_EQ(bounds.front(), 0u);
    EXPECT_EQ(bounds.back(), chunks);
    const double ideal = static_cast<double>(list.pairs()) / parts;
    for (int t = 0; t < parts; ++t) {
      ASSERT_LE(bounds[t], bounds[t + 1]);
      std::size_t share = 0;
      for (std::size_t c = bounds[t]; c < bounds[t + 1]; ++c) share += pairs_in_chunk(c);
      EXPECT_LE(std::abs(static_cast<double>(share) - ideal), static_cast<double>(largest_chunk));
    }
  }
  // An equal share of rows would be far off here: the first half of the rows holds 3/4 or more.
  EXPECT_GT(list.row_start[n / 2], 0.7 * list.pairs());
}

}  // namespace
}  // namespace meniscus::dem
