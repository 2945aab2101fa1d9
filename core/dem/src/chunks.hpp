#pragma once
// Grains are handled in fixed chunks of consecutive rows: each chunk's sums are made in one order
// and reduced in chunk order, so that the results do not depend on the number of threads.
#include <algorithm>
#include <cstddef>

namespace meniscus::dem {

inline constexpr std::size_t kChunk = 32;  // rows per chunk (fixed: determinism)

inline std::size_t chunk_count(std::size_t grains) {
  return (grains + kChunk - 1) / kChunk;
}

// One past the last grain of chunk c.
inline std::size_t chunk_end(std::size_t c, std::size_t grains) {
  return std::min(grains, (c + 1) * kChunk);
}

}  // namespace meniscus::dem
