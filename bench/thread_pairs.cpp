// Two threads against one on the benchmark box, timed in interleaved bursts of the same moment.
// A virtual machine's speed drifts by 10-25 % within minutes, and what two cores give together
// depends on the host (another guest on a sibling hyperthread, shared caches and memory): so each
// round times three bursts of the same prepared state, in rotating order:
//   one      the one-thread engine;
//   copies   two independent one-thread engines at once, one pinned to each CPU: the throughput of
//            perfectly parallel work at that moment, the ceiling for two threads;
//   two      the two-thread engine.
// Per round: speedup = two / one and ceiling = copies / one. Prints one CSV row per round, then
// rows median, q25 and q75 with each column's median and quartiles over the rounds.
// Usage: thread_pairs N [rounds=20] [burst_s=0.2] [effects=0]
//   N = 1000, 4000, 16000 or 64000; effects: the row of bench_engine's effects benchmark (0 dry,
//   1 capillary, 2 capillary + viscous bridge, 3 rolling resistance), on the same state.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sched.h>

#include <CLI/CLI.hpp>

#include "burst_timing.hpp"
#include "meniscus/dem/packing.hpp"
#include "sheared_box.hpp"

namespace {

using meniscus::bench::BoxSpec;
using meniscus::bench::quantile;
using meniscus::bench::seconds_for;
namespace dem = meniscus::dem;

// An engine on `threads` threads in the state `bytes` (a checkpoint of the prepared box).
std::unique_ptr<dem::Engine> engine_from(BoxSpec spec, int threads, const std::string& bytes) {
  spec.threads = threads;
  const dem::EngineParams params = meniscus::bench::benchmark_params(spec);
  dem::Packing shape = dem::random_packing(params.grains, 0.3, 7);
  auto engine = dem::make_engine(params, std::move(shape.grains), shape.box);
  engine->load(bytes);
  return engine;
}

// Restricts the calling thread to one CPU (cpu >= 0) or lets it run on all (cpu < 0). The
// two-thread engine's worker thread was created before any pinning and keeps the full set.
void pin_to(int cpu, const cpu_set_t& all) {
  cpu_set_t set = all;
  if (cpu >= 0) {
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
  }
  if (sched_setaffinity(0, sizeof(set), &set) != 0)
    throw std::runtime_error("cannot pin to CPU " + std::to_string(cpu));
}

}  // namespace

int main(int argc, char** argv) try {
  CLI::App app{"Two threads against one and against two one-thread copies, in interleaved bursts"};
  int n = 0, rounds = 20, effects = 0;
  double burst_s = 0.2;
  app.add_option("N", n, "grains")->required()->check(CLI::IsMember(meniscus::bench::kBoxSizes));
  meniscus::bench::add_burst_options(app, rounds, burst_s);
  app.add_option("effects", effects,
                 "bench_engine's effects row (0 dry, 1 capillary, 2 capillary + viscous bridge, 3 "
                 "rolling resistance)")
      ->check(CLI::Range(0, static_cast<int>(meniscus::dem::Effects::size)));
  CLI11_PARSE(app, argc, argv);
  BoxSpec spec = meniscus::bench::dry_box_of(n);
  std::string law;
  spec.effects = meniscus::bench::effect_row(effects, law);
  std::fprintf(stderr, "thread_pairs: N = %d, %s\n", n, law.c_str());
  const std::string state = meniscus::bench::make_sheared_box(spec)->save();
  auto one = engine_from(spec, 1, state);
  auto copy = engine_from(spec, 1, state);
  auto two = engine_from(spec, 2, state);
  cpu_set_t all;
  if (sched_getaffinity(0, sizeof(all), &all) != 0 || !CPU_ISSET(0, &all) || !CPU_ISSET(1, &all))
    throw std::runtime_error("needs CPUs 0 and 1");
  // Burst length from a first timing of the single thread; the two-thread engine's first steps
  // also create its worker thread, before any pinning.
  std::uint64_t steps = 20;
  seconds_for(*two, steps);
  seconds_for(*copy, steps);
  const double probe = seconds_for(*one, steps);
  steps = std::max<std::uint64_t>(20, static_cast<std::uint64_t>(burst_s / probe * steps));
  // Both copies at once: the wall time until the later one is done.
  auto copies_seconds = [&] {
    const auto start = std::chrono::steady_clock::now();
    std::thread other([&] {
      pin_to(1, all);
      copy->advance(steps);
    });
    pin_to(0, all);
    one->advance(steps);
    pin_to(-1, all);
    other.join();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::printf(
      "round,steps,one_thread_particle_steps_per_s,two_copies_particle_steps_per_s,"
      "two_threads_particle_steps_per_s,speedup,ceiling\n");
  auto print_row = [&](const std::string& round, double one_rate, double copies_rate,
                       double two_rate, double speedup, double ceiling) {
    std::printf("%s,%llu,%.4g,%.4g,%.4g,%.3f,%.3f\n", round.c_str(),
                static_cast<unsigned long long>(steps), one_rate, copies_rate, two_rate, speedup,
                ceiling);
  };
  const double work = static_cast<double>(n) * static_cast<double>(steps);
  std::vector<double> speedups, ceilings, rate_one, rate_copies, rate_two;
  for (int r = 0; r < rounds; ++r) {
    double seconds[3] = {};  // one, copies, two
    for (int b = 0; b < 3; ++b) {
      const int which = (b + r) % 3;
      if (which == 0) seconds[0] = seconds_for(*one, steps);
      if (which == 1) seconds[1] = copies_seconds();
      if (which == 2) seconds[2] = seconds_for(*two, steps);
    }
    rate_one.push_back(work / seconds[0]);
    rate_copies.push_back(2 * work / seconds[1]);
    rate_two.push_back(work / seconds[2]);
    speedups.push_back(rate_two.back() / rate_one.back());
    ceilings.push_back(rate_copies.back() / rate_one.back());
    print_row(std::to_string(r), rate_one.back(), rate_copies.back(), rate_two.back(),
              speedups.back(), ceilings.back());
  }
  const std::pair<const char*, double> summaries[] = {
      {"median", 0.5}, {"q25", 0.25}, {"q75", 0.75}};
  for (const auto& [label, q] : summaries)
    print_row(label, quantile(rate_one, q), quantile(rate_copies, q), quantile(rate_two, q),
              quantile(speedups, q), quantile(ceilings, q));
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "thread_pairs: %s\n", e.what());
  return 1;
}
