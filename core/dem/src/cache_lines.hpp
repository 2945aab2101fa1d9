#pragma once
// A store to a cache line that another core's cache also holds waits until that copy is
// invalidated, which between the cores of a virtual machine can take several hundred
// nanoseconds. A loop that computes and writes such lines one after another stalls on each in
// turn once its store queue is full; writing one byte of each first, unchanged, lets all their
// requests be in flight together. (A write prefetch did not do this on the AMD EPYC measured.)
#include <cstddef>

namespace meniscus::dem {

inline constexpr std::size_t kCacheLine = 64;

// Rewrites, unchanged, one byte of every cache line that values [first, first + count) span.
// The values must be this thread's alone while it runs.
template <class T>
void claim_cache_lines(T* first, std::size_t count) {
  auto* bytes = reinterpret_cast<volatile unsigned char*>(first);
  const std::size_t size = count * sizeof(T);
  if (size == 0) return;
  for (std::size_t b = 0; b < size; b += kCacheLine) bytes[b] = bytes[b];
  bytes[size - 1] = bytes[size - 1];
}

}  // namespace meniscus::dem
