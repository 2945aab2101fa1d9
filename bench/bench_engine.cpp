// Particle-steps per second of the engine on the dense dry sheared box (and with effects on).
// Counters: particle_steps_per_s (the figure of merit), pairs_per_particle, contacts per grain.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "shear_engine.hpp"
#include "sheared_box.hpp"

namespace {

using meniscus::bench::BoxSpec;

void run(benchmark::State& state, BoxSpec spec) {
  auto engine = meniscus::bench::make_sheared_box(spec);
  const auto n = engine->particles().size();
  const std::uint64_t steps = std::max<std::uint64_t>(20, 4'000'000 / n);
  for (auto _ : state) engine->advance(steps);
  const auto m = engine->measure();
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(n * steps) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["particles"] = static_cast<double>(n);
  state.counters["threads"] = spec.threads;
  state.counters["pairs_per_particle"] = m.pairs_per_grain;
  state.counters["contacts_per_particle"] = m.coordination;
}

// Every size tiles the same prepared 1000-grain cell (1x1x1, 2x2x1, 4x2x2, 4x4x4), so that the
// cost per particle-step compares one state at four sizes.
void dry(benchmark::State& state) {
  BoxSpec spec;
  try {
    spec = meniscus::bench::dry_box_of(static_cast<int>(state.range(0)));
  } catch (const std::invalid_argument& e) {
    state.SkipWithError(e.what());
    return;
  }
  spec.threads = static_cast<int>(state.range(1));
  run(state, spec);
}

void effects(benchmark::State& state) {
  BoxSpec spec;
  spec.base_grains = 1000;
  spec.tiles = {2, 2, 1};  // N = 4000, the state of dry/N:4000
  spec.threads = 1;
  std::string label;
  spec.effects = meniscus::bench::effect_row(state.range(0), label);
  state.SetLabel(label);
  run(state, spec);
}

// "A dry scene pays nothing for the effects": the dry state run through the full build's
// selection table (make_engine) against the contact-law-alone instantiation built directly.
void selection(benchmark::State& state) {
  BoxSpec spec;
  spec.base_grains = 1000;
  spec.tiles = {2, 2, 1};  // N = 4000, the state of dry/N:4000
  auto prepared = meniscus::bench::make_sheared_box(spec);
  const auto params = meniscus::bench::benchmark_params(spec);
  std::unique_ptr<meniscus::dem::Engine> engine;
  if (state.range(0) == 0) {
    engine = meniscus::dem::make_engine(params, prepared->particles(), prepared->box());
    state.SetLabel("make_engine table (full build)");
  } else {
    engine = std::make_unique<meniscus::dem::ShearEngine<meniscus::dem::EffectSet{}>>(
        params, prepared->particles(), prepared->box());
    state.SetLabel("contact law alone (direct)");
  }
  engine->set_phase(meniscus::dem::Phase::kShear);
  engine->set_shear_rate(50);
  engine->advance(200);
  const auto n = engine->particles().size();
  const std::uint64_t steps = 1000;
  for (auto _ : state) engine->advance(steps);
  // The same counters as the other benchmarks: the CSV reporter wants them in every row.
  const auto m = engine->measure();
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(n * steps) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["particles"] = static_cast<double>(n);
  state.counters["threads"] = 1;
  state.counters["pairs_per_particle"] = m.pairs_per_grain;
  state.counters["contacts_per_particle"] = m.coordination;
}

}  // namespace

BENCHMARK(selection)
    ->DenseRange(0, 1)
    ->ArgNames({"direct"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0)
    ->Repetitions(3);
BENCHMARK(dry)
    ->ArgsProduct({{meniscus::bench::kBoxSizes.begin(), meniscus::bench::kBoxSizes.end()}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(effects)
    ->DenseRange(0, meniscus::dem::Effects::size)
    ->ArgNames({"effects"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_MAIN();
