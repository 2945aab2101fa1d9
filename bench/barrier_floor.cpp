// The synchronisation floor of the two-thread step: what one OpenMP barrier costs on this machine,
// and what that leaves of the ideal speedup. A team step (core/dem/src/shear_engine.hpp,
// advance_in_team) waits at four barriers: after the drift, after the pair loop, after the
// gather, and at the end of the serial close of the step. With t1 the one-thread time of a step
// and b the cost of a barrier, two threads take at least t1 / 2 + 4 b even when no cache line
// moves between the cores, so the speedup is at most t1 / (t1 / 2 + 4 b).
// Prints CSV, one row per size: the barrier cost (median, lowest and highest of 9 rounds of 20000
// barriers) and that bound for the given one-thread costs per particle-step at N = 1000, 4000,
// 16000 and 64000 (bench/size_rounds).
// Usage: barrier_floor [cost_ns_1000 cost_ns_4000 cost_ns_16000 cost_ns_64000]
#include <omp.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

constexpr int kBarriersPerStep = 4;
constexpr int kBarriersPerRound = 20000;

// Seconds per barrier of a two-thread team, over one round.
double barrier_seconds() {
  const auto start = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(2)
  {
    for (int b = 0; b < kBarriersPerRound; ++b) {
#pragma omp barrier
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return total / kBarriersPerRound;
}

}  // namespace

int main(int argc, char** argv) try {
  constexpr std::array<int, 4> kSizes{1000, 4000, 16000, 64000};
  std::array<double, 4> cost_ns{80, 100, 115, 120};
  CLI::App app{"The cost of a two-thread barrier and the speedup it leaves"};
  std::vector<double> given;
  app.add_option("cost_ns", given,
                 "one-thread cost per particle-step [ns] at N = 1000, 4000, 16000, 64000")
      ->expected(0, 4)
      ->check(CLI::Range(1.0, 1e6));
  CLI11_PARSE(app, argc, argv);
  std::copy(given.begin(), given.end(), cost_ns.begin());
  barrier_seconds();  // creates the team's thread
  std::vector<double> samples;
  for (int r = 0; r < 9; ++r) samples.push_back(barrier_seconds());
  std::sort(samples.begin(), samples.end());
  const double barrier = samples[samples.size() / 2];
  std::printf(
      "n,cost_ns_per_particle_step,one_thread_step_us,barriers_per_step,barrier_us,"
      "barrier_lowest_us,barrier_highest_us,barrier_rounds,max_speedup\n");
  for (std::size_t s = 0; s < kSizes.size(); ++s) {
    const int n = kSizes[s];
    const double t1 = n * cost_ns[s] * 1e-9;
    std::printf("%d,%.2f,%.1f,%d,%.2f,%.2f,%.2f,%zu,%.2f\n", n, cost_ns[s], t1 * 1e6,
                kBarriersPerStep, barrier * 1e6, samples.front() * 1e6, samples.back() * 1e6,
                samples.size(), t1 / (0.5 * t1 + kBarriersPerStep * barrier));
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "barrier_floor: %s\n", e.what());
  return 1;
}
