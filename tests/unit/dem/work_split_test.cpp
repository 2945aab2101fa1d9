// The adaptive split of a parallel phase between threads (core/dem/src/work_split.hpp): the
// bounds move towards the faster thread until the measured times balance, and every chunk stays
// owned by exactly one part.
#include "work_split.hpp"

#include <gtest/gtest.h>

#include <vector>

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

}  // namespace
}  // namespace meniscus::dem
