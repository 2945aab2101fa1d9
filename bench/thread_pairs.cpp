// Two threads against one on the benchmark box, timed in paired bursts: the same prepared state
// is loaded into a one-thread and a two-thread engine, which then take turns for a short burst
// each. A virtual machine's speed drifts by 10-25 % within minutes; two bursts a fraction of a
// second apart share their moment, so the ratio of each pair measures the threads, not the
// moment. Prints one CSV row per pair and the median and quartiles of the ratios.
// Usage: thread_pairs N [pairs=20] [burst_s=0.2]   (N = 1000, 4000, 16000 or 64000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "meniscus/dem/packing.hpp"
#include "sheared_box.hpp"

namespace {

using meniscus::bench::BoxSpec;
namespace dem = meniscus::dem;

BoxSpec spec_for(int n) {
  BoxSpec spec;
  spec.base_grains = 1000;
  if (n == 4000) spec.tiles = {2, 2, 1};
  if (n == 16000) spec.tiles = {4, 2, 2};
  if (n == 64000) spec.tiles = {4, 4, 4};
  if (spec.grains() != static_cast<std::uint32_t>(n))
    throw std::invalid_argument("N must be 1000, 4000, 16000 or 64000 (tilings of the base cell)");
  return spec;
}

// An engine on `threads` threads in the state `bytes` (a checkpoint of the prepared box).
std::unique_ptr<dem::Engine> engine_from(BoxSpec spec, int threads, const std::string& bytes) {
  spec.threads = threads;
  const dem::EngineParams params = meniscus::bench::benchmark_params(spec);
  dem::Packing shape = dem::random_packing(params.grains, 0.3, 7);
  auto engine = dem::make_engine(params, std::move(shape.grains), shape.box);
  engine->load(bytes);
  return engine;
}

double seconds_for(dem::Engine& engine, std::uint64_t steps) {
  const auto start = std::chrono::steady_clock::now();
  engine.advance(steps);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr, "usage: thread_pairs N [pairs=20] [burst_s=0.2]\n");
    return 2;
  }
  const int n = std::stoi(argv[1]);
  const int pairs = argc > 2 ? std::stoi(argv[2]) : 20;
  const double burst_s = argc > 3 ? std::stod(argv[3]) : 0.2;
  const BoxSpec spec = spec_for(n);
  const std::string state = meniscus::bench::make_sheared_box(spec)->save();
  auto one = engine_from(spec, 1, state);
  auto two = engine_from(spec, 2, state);
  // Burst length from a first timing of the single thread; both warm their caches first.
  std::uint64_t steps = 20;
  const double probe = seconds_for(*one, steps);
  seconds_for(*two, steps);
  steps = std::max<std::uint64_t>(20, static_cast<std::uint64_t>(burst_s / probe * steps));
  std::printf(
      "pair,steps,one_thread_particle_steps_per_s,two_threads_particle_steps_per_s,ratio\n");
  std::vector<double> ratios, rate_one, rate_two;
  for (int p = 0; p < pairs; ++p) {
    // Alternate which goes first, so that neither always follows the other.
    double t1 = 0, t2 = 0;
    if (p % 2 == 0) {
      t1 = seconds_for(*one, steps);
      t2 = seconds_for(*two, steps);
    } else {
      t2 = seconds_for(*two, steps);
      t1 = seconds_for(*one, steps);
    }
    const double work = static_cast<double>(n) * static_cast<double>(steps);
    rate_one.push_back(work / t1);
    rate_two.push_back(work / t2);
    ratios.push_back(t1 / t2);
    std::printf("%d,%llu,%.4g,%.4g,%.3f\n", p, static_cast<unsigned long long>(steps),
                rate_one.back(), rate_two.back(), ratios.back());
  }
  std::printf(
      "# N %d: two threads / one, median %.3f (quartiles %.3f-%.3f) over %d pairs; "
      "one thread median %.3g, two threads median %.3g particle-steps/s\n",
      n, quantile(ratios, 0.5), quantile(ratios, 0.25), quantile(ratios, 0.75), pairs,
      quantile(rate_one, 0.5), quantile(rate_two, 0.5));
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "thread_pairs: %s\n", e.what());
  return 1;
}
