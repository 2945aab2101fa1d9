// Cost per particle-step at N = 1000, 4000, 16000 and 64000 on one thread, timed in interleaved
// bursts of the same moment. This virtual machine's speed drifts by 10-25 % within minutes (and
// the one-thread rate of one size by up to 40 % between runs), so sizes timed minutes apart
// compare moments, not sizes. Each round times one burst of each size, in rotating order, on
// the one CPU the process is pinned to (no migration between vCPUs of unequal speed).
// Per round: each size's cost [ns per particle-step] and the farthest size's distance from the
// mean of the four, the flatness measure of the target (+-15 %). Prints one CSV row per round,
// then a row median (each column's median over the rounds) and a row of_medians (the medians,
// with the farthest of them from their mean).
// Usage: size_rounds [rounds=16] [burst_s=0.2] [cpu=0]
#include <sched.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "burst_timing.hpp"
#include "sheared_box.hpp"

namespace {

namespace dem = meniscus::dem;
using meniscus::bench::quantile;
using meniscus::bench::seconds_for;

constexpr auto kSizes = meniscus::bench::kBoxSizes;

// The farthest of `costs` from their mean, relative to the mean.
template <std::size_t K>
double farthest_from_mean(const std::array<double, K>& costs) {
  double mean = 0;
  for (double c : costs) mean += c / K;
  double worst = 0;
  for (double c : costs) worst = std::max(worst, std::abs(c - mean) / mean);
  return worst;
}

}  // namespace

int main(int argc, char** argv) try {
  CLI::App app{"One-thread cost per particle-step at four sizes, in interleaved bursts"};
  int rounds = 16, cpu = 0;
  double burst_s = 0.2;
  meniscus::bench::add_burst_options(app, rounds, burst_s);
  app.add_option("cpu", cpu, "the CPU to pin to")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof(set), &set) != 0)
    throw std::runtime_error("cannot pin to CPU " + std::to_string(cpu));

  std::vector<std::unique_ptr<dem::Engine>> engines;
  std::vector<std::uint64_t> steps;
  for (int n : kSizes) {
    meniscus::bench::BoxSpec spec = meniscus::bench::dry_box_of(n);
    spec.threads = 1;
    engines.push_back(meniscus::bench::make_sheared_box(spec));
    const std::uint64_t probe = 20;
    const double seconds = seconds_for(*engines.back(), probe);
    steps.push_back(std::max<std::uint64_t>(
        probe, static_cast<std::uint64_t>(burst_s / seconds * static_cast<double>(probe))));
  }

  std::printf("round,cost_ns_1000,cost_ns_4000,cost_ns_16000,cost_ns_64000,farthest_pct\n");
  auto print_row = [](const std::string& round, const std::array<double, kSizes.size()>& cost,
                      double farthest) {
    std::printf("%s,%.2f,%.2f,%.2f,%.2f,%.1f\n", round.c_str(), cost[0], cost[1], cost[2], cost[3],
                100 * farthest);
  };
  std::array<std::vector<double>, kSizes.size()> costs;
  std::vector<double> farthest;
  for (int r = 0; r < rounds; ++r) {
    std::array<double, kSizes.size()> cost{};
    for (std::size_t b = 0; b < kSizes.size(); ++b) {
      const std::size_t s = (b + static_cast<std::size_t>(r)) % kSizes.size();
      const double seconds = seconds_for(*engines[s], steps[s]);
      cost[s] = seconds / (static_cast<double>(kSizes[s]) * static_cast<double>(steps[s])) * 1e9;
      costs[s].push_back(cost[s]);
    }
    farthest.push_back(farthest_from_mean(cost));
    print_row(std::to_string(r), cost, farthest.back());
  }
  std::array<double, kSizes.size()> medians{};
  for (std::size_t s = 0; s < kSizes.size(); ++s) medians[s] = quantile(costs[s], 0.5);
  print_row("median", medians, quantile(farthest, 0.5));
  print_row("of_medians", medians, farthest_from_mean(medians));
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "size_rounds: %s\n", e.what());
  return 1;
}
