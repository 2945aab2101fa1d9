#pragma once
// Timing helpers shared by the paired-burst benchmarks (thread_pairs, size_rounds).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#include <CLI/CLI.hpp>

#include "meniscus/dem/engine.hpp"

namespace meniscus::bench {

// The positional options every paired-burst program takes next: rounds, then seconds per burst.
inline void add_burst_options(CLI::App& app, int& rounds, double& burst_s) {
  app.add_option("rounds", rounds, "rounds of bursts, one of each kind per round")
      ->check(CLI::Range(1, 100000));
  app.add_option("burst_s", burst_s, "seconds per burst")->check(CLI::Range(1e-3, 60.0));
}

// Wall time of advancing `engine` by `steps` [s].
inline double seconds_for(dem::Engine& engine, std::uint64_t steps) {
  const auto start = std::chrono::steady_clock::now();
  engine.advance(steps);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The q-quantile of v, linear between order statistics (q = 0.5: the median).
inline double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace meniscus::bench
