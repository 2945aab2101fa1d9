#include "meniscus/runner/runner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/packing.hpp"
#include "meniscus/rheology/steady_state.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_bytes.hpp"
#include "meniscus/scene/step_limits.hpp"
#include "run_state.hpp"

namespace meniscus::runner {

namespace {

using Clock = std::chrono::steady_clock;

// Without a limit from the caller, a run still needs step counts that its 64-bit counters (and
// the rounding of doubles to them) hold, with room to extend the run towards a target.
constexpr std::uint64_t kMaxCountableSteps = 1'000'000'000'000'000'000;

// Refuses the plan before any step when its sheared run or preparation is over the limit.
void check_step_limit(const scene::RunPlan& plan, const RunOptions& options) {
  if (const auto excess =
          scene::step_limit_excess(plan, options.max_steps.value_or(kMaxCountableSteps)))
    throw InputError("max_steps", *excess);
}

// CPU time of this run: the calling thread's when the engine runs on it alone (a daemon runs
// several jobs in one process), the whole process's when OpenMP threads share the work.
double run_cpu_s(int threads) {
  rusage usage{};
  getrusage(threads > 1 ? RUSAGE_SELF : RUSAGE_THREAD, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Everything one run needs in one place; the loops below are its methods.
// A scene with its accuracy target resolved into knobs (the quote kept), or as given.
struct Resolved {
  v1::Scene scene;
  std::optional<v1::Quote> quote;
  v1::CostAndErrorModel model;
};

Resolved resolve(const v1::Scene& scene, const RunOptions& options) {
  Resolved r{scene, std::nullopt,
             options.accuracy_model ? *options.accuracy_model : accuracy::default_model()};
  if (scene.has_accuracy()) {
    accuracy::Resolved chosen = accuracy::resolve_accuracy(scene, r.model);
    spdlog::info(
        "accuracy target resolved: N = {}, strain {}, timestep fraction {}, kappa {:.3g}; "
        "predicted {:.3g} CPU s, mu_eff +- {:.3g}, phi +- {:.3g}",
        chosen.quote.particles(), chosen.quote.strain(), chosen.quote.timestep_fraction(),
        chosen.quote.kappa(), chosen.quote.predicted_cpu_s(), chosen.quote.predicted_mu_eff_err(),
        chosen.quote.predicted_solid_fraction_err());
    r.scene = std::move(chosen.scene);
    r.quote = std::move(chosen.quote);
  }
  return r;
}

class Run {
 public:
  Run(const v1::Scene& scene, const RunOptions& options) : Run(resolve(scene, options), options) {}

  Run(Resolved resolved, const RunOptions& options)
      : options_(options),
        plan_(scene::plan_run(resolved.scene, options.threads)),
        key_(scene::deterministic_bytes(resolved.scene)),
        quote_(std::move(resolved.quote)),
        model_(std::move(resolved.model)) {
    check_step_limit(plan_, options);
    dem::Packing packing = dem::random_packing(
        plan_.engine.grains, plan_.engine.preparation.initial_solid_fraction, plan_.seed);
    engine_ = dem::make_engine(plan_.engine, std::move(packing.grains), packing.box,
                               options.energy_audit);
    if (options.resume_from) {
      std::string engine_bytes;
      load_run_state(*options.resume_from, key_, state_, engine_bytes);
      engine_->load(engine_bytes);
      spdlog::info("resumed at shear step {} (strain {:.4f})", state_.shear_steps,
                   engine_->clock().strain);
    }
    const double strain_per_step = plan_.shear_rate_per_s * plan_.timestep_s;
    steps_per_sample_ =
        std::max<std::uint64_t>(1, std::llround(plan_.sample_every_strain / strain_per_step));
    planned_steps_ =
        std::max<std::uint64_t>(steps_per_sample_, std::llround(plan_.strain / strain_per_step));
    total_steps_ = std::max(planned_steps_, state_.target_shear_steps);
    cpu_at_start_ = run_cpu_s(options_.threads);
  }

  RunResult execute() {
    if (!state_.shearing) {
      if (auto stopped = prepare()) return *stopped;
    }
    for (;;) {
      if (auto stopped = shear()) return *stopped;
      if (!extend_towards_target()) break;
    }
    return finish("ok");
  }

 private:
  // An accuracy-targeted run short of its target: longer averaging shrinks the standard error
  // like 1/sqrt(window), so ask for the window the target needs (10 % more), within the cap.
  bool extend_towards_target() {
    if (!quote_) return false;
    const v1::Summary s = summary("ok");
    if (s.accuracy_met()) return false;
    double ratio = 1;
    if (quote_->has_target_mu_eff_abs() && s.mu_eff_err() > 0)
      ratio = std::max(ratio, s.mu_eff_err() / quote_->target_mu_eff_abs());
    if (quote_->has_target_solid_fraction_abs() && s.solid_fraction_err() > 0)
      ratio = std::max(ratio, s.solid_fraction_err() / quote_->target_solid_fraction_abs());
    const double window = s.strain() - s.steady_from_strain();
    // No steady window yet (still drifting): half the planned strain more; never less than a
    // quarter of it, so a run near its target does not creep on in tiny steps.
    const double wanted = s.steady_state_found()
                              ? std::max(s.steady_from_strain() + 1.1 * window * ratio * ratio,
                                         s.strain() + 0.25 * plan_.strain)
                              : s.strain() + 0.5 * plan_.strain;
    const double cap = plan_.strain * std::max(1.0, model_.max_strain_extension());
    const double strain = std::min(wanted, cap);
    const double strain_per_step = plan_.shear_rate_per_s * plan_.timestep_s;
    const auto steps = static_cast<std::uint64_t>(std::llround(strain / strain_per_step));
    if (steps <= total_steps_ + steps_per_sample_) return false;  // at the cap: report the miss
    spdlog::info(
        "standard errors mu_eff {:.3g}, phi {:.3g} miss the target: extending the strain "
        "from {:.3g} to {:.3g}",
        s.mu_eff_err(), s.solid_fraction_err(), s.strain(), strain);
    total_steps_ = steps;
    state_.target_shear_steps = steps;
    return true;
  }

  std::optional<RunResult> prepare() {
    const auto t0 = Clock::now();
    const double wall_before = state_.prep_wall_s;
    const double t_i = plan_.inertial_time_s;
    const std::uint64_t chunk =
        std::max<std::uint64_t>(1, std::llround(0.05 * t_i / plan_.timestep_s));
    double total_mass = 0;
    for (double m : engine_->particles().mass) total_mass += m;
    const double d = plan_.engine.grains.diameter_m;
    // The time cap in steps too: a clock that a tiny step no longer advances would never reach it.
    const double step_cap = 2 * scene::preparation_steps(plan_) + static_cast<double>(chunk);
    auto last_progress = Clock::now() - std::chrono::hours(1);
    engine_->set_phase(dem::Phase::kPreparation);
    while (true) {
      engine_->advance(chunk);
      state_.prep_steps += chunk;
      const dem::Measurement m = engine_->measure();
      engine_->reset_averages();
      const double pressure = (m.stress_pa(0, 0) + m.stress_pa(1, 1) + m.stress_pa(2, 2)) / 3;
      const double v_rms = std::sqrt(2 * m.kinetic_energy_j / total_mass);
      const bool settled = plan_.constant_volume
                               ? m.solid_fraction >= plan_.engine.shear.solid_fraction * (1 - 1e-9)
                               : std::abs(pressure / plan_.normal_stress_pa - 1) < 0.02;
      const bool calm = v_rms < 1e-3 * d / t_i;
      const double prep_time = engine_->clock().time_s;
      spdlog::debug(
          "preparation t = {:.3f} t_i: pressure / target {:.4f}, v_rms t_i / d {:.3g}, "
          "solid fraction {:.4f}",
          prep_time / t_i, pressure / plan_.normal_stress_pa, v_rms * t_i / d, m.solid_fraction);
      state_.prep_wall_s = wall_before + seconds_since(t0);
      if (settled && calm) break;
      if (prep_time > plan_.preparation_max_time_s) {
        spdlog::warn(
            "preparation stopped at its time cap ({:.3g} s) before settling: pressure "
            "{:.4g} Pa, v_rms {:.3g} m/s; the shear transient will absorb the rest",
            plan_.preparation_max_time_s, pressure, v_rms);
        break;
      }
      if (static_cast<double>(state_.prep_steps) > step_cap)
        throw NumericalError(
            fmt::format("the preparation did not reach its time cap of {:.3g} s in {} steps of "
                        "{:.3g} s: the clock no longer advances by so small a step",
                        plan_.preparation_max_time_s, state_.prep_steps, plan_.timestep_s));
      if (seconds_since(last_progress) >= options_.progress_interval_s) {
        last_progress = Clock::now();
        report("preparation", 0, m);
      }
      if (auto stopped = obey_control()) return stopped;
    }
    state_.preparation_solid_fraction = engine_->measure().solid_fraction;
    state_.shearing = true;
    engine_->set_phase(dem::Phase::kShear);
    engine_->set_shear_rate(plan_.shear_rate_per_s);
    engine_->reset_averages();
    state_.stored_energy_at_shear_start_j = engine_->energy().stored_j();
    spdlog::info("prepared in {} steps ({:.2f} s): solid fraction {:.4f}", state_.prep_steps,
                 state_.prep_wall_s, state_.preparation_solid_fraction);
    return std::nullopt;
  }

  std::optional<RunResult> shear() {
    auto t0 = Clock::now();
    double wall_before = state_.shear_wall_s;
    std::uint64_t chunk = 64;
    auto last_progress = Clock::now() - std::chrono::hours(1);
    auto last_checkpoint = Clock::now();
    while (state_.shear_steps < total_steps_) {
      const std::uint64_t next_sample =
          std::min(total_steps_, (state_.shear_steps / steps_per_sample_ + 1) * steps_per_sample_);
      std::uint64_t n = std::min(next_sample - state_.shear_steps, chunk);
      if (options_.stop_after_steps && state_.shear_steps < *options_.stop_after_steps)
        n = std::min(n, *options_.stop_after_steps - state_.shear_steps);
      const auto chunk_start = Clock::now();
      engine_->advance(n);
      state_.shear_steps += n;
      // Aim at ~0.05 s of work between two looks at the caller.
      const double chunk_s = seconds_since(chunk_start);
      chunk = std::clamp<std::uint64_t>(
          chunk_s > 0 ? static_cast<std::uint64_t>(n * 0.05 / chunk_s) : chunk * 2, 1, 100000);
      if (state_.shear_steps == next_sample) record_sample();
      state_.shear_wall_s = wall_before + seconds_since(t0);

      if (options_.on_progress && seconds_since(last_progress) >= options_.progress_interval_s) {
        last_progress = Clock::now();
        report("shear", engine_->clock().strain,
               state_.series.empty() ? engine_->measure() : dem::Measurement{});
      }
      if (options_.stop_after_steps && state_.shear_steps == *options_.stop_after_steps &&
          state_.shear_steps < total_steps_)
        return suspend();
      if (options_.checkpoint_interval_s > 0 && options_.on_checkpoint &&
          seconds_since(last_checkpoint) >= options_.checkpoint_interval_s) {
        options_.on_checkpoint(checkpoint());
        last_checkpoint = Clock::now();
      }
      if (auto stopped = obey_control()) return stopped;
    }
    return std::nullopt;
  }

  void record_sample() {
    const dem::Measurement m = engine_->measure();
    engine_->reset_averages();
    const auto& clock = engine_->clock();
    SeriesRow row;
    row.strain = clock.strain;
    row.time_s = state_.shear_steps * plan_.timestep_s;
    row.mu_eff = m.mu_eff;
    row.solid_fraction = m.solid_fraction;
    row.coordination = m.coordination;
    row.normal_stress_pa = m.stress_pa(1, 1);
    row.shear_stress_pa = -m.stress_pa(0, 1);
    row.cell_height_m = m.cell_length_m.y();
    row.kinetic_energy_j = m.kinetic_energy_j;
    row.max_overlap_over_d = m.max_overlap_over_d;
    state_.series.push_back(row);
    state_.extras.push_back({m.stress_pa(0, 0), m.stress_pa(2, 2), m.coordination_non_rattlers,
                             m.bridges_per_grain, m.pairs_per_grain});
    state_.max_overlap_over_d = std::max(state_.max_overlap_over_d, m.max_overlap_over_d);
    if (plan_.morphology) state_.morphology.push_back(sample_morphology(*engine_));
    if (options_.on_sample) options_.on_sample(row);
  }

  void report(const char* phase, double strain, const dem::Measurement& m) {
    if (!options_.on_progress) return;
    Progress p;
    p.phase = phase;
    p.step = engine_->clock().step;
    p.strain = strain;
    p.target_strain = total_steps_ * plan_.shear_rate_per_s * plan_.timestep_s;
    const double wall = state_.shear_wall_s;
    p.steps_per_s = wall > 0 ? state_.shear_steps / wall : 0;
    p.eta_s = p.steps_per_s > 0 ? (total_steps_ - state_.shear_steps) / p.steps_per_s : 0;
    if (!state_.series.empty()) {
      p.mu_eff = state_.series.back().mu_eff;
      p.solid_fraction = state_.series.back().solid_fraction;
      p.normal_stress_pa = state_.series.back().normal_stress_pa;
    } else {
      p.mu_eff = m.mu_eff;
      p.solid_fraction = m.solid_fraction;
      p.normal_stress_pa = m.stress_pa(1, 1);
    }
    options_.on_progress(p);
  }

  std::optional<RunResult> obey_control() {
    if (!options_.poll_control) return std::nullopt;
    switch (options_.poll_control()) {
      case Control::kContinue:
        return std::nullopt;
      case Control::kCancel:
        return finish("cancelled");
      case Control::kSuspend:
        return suspend();
    }
    return std::nullopt;
  }

  std::string checkpoint() {
    state_.cpu_s += run_cpu_s(options_.threads) - cpu_at_start_;
    cpu_at_start_ = run_cpu_s(options_.threads);
    return save_run_state(key_, state_, engine_->save());
  }

  RunResult suspend() {
    if (options_.on_checkpoint) options_.on_checkpoint(checkpoint());
    return finish("suspended");
  }

  // The summary: the run's description, then the averages over the steady window and the
  // state they belong to.
  RunResult finish(const std::string& status);
  v1::Summary summary(const std::string& status) const;
  void describe(v1::Summary& s) const;
  double summarize_steady_flow(v1::Summary& s) const;  // returns the mean sigma_yy
  void summarize_state(double measured_normal_stress_pa, v1::Summary& s) const;
  void summarize_accuracy(v1::Summary& s) const;

  RunOptions options_;
  scene::RunPlan plan_;
  std::string key_;
  std::unique_ptr<dem::Engine> engine_;
  std::optional<v1::Quote> quote_;  // accuracy-targeted scenes only
  v1::CostAndErrorModel model_;
  RunState state_;
  std::uint64_t steps_per_sample_ = 1;
  std::uint64_t planned_steps_ = 1;
  std::uint64_t total_steps_ = 1;
  double cpu_at_start_ = 0;
};

RunResult Run::finish(const std::string& status) {
  RunResult result;
  result.series = state_.series;
  for (std::size_t k = 0; k < state_.morphology.size() && k < state_.series.size(); ++k) {
    result.morphology_series.push_back(
        {state_.series[k].strain, summarize_morphology(std::span(state_.morphology).subspan(k, 1),
                                                       plan_.engine.grains.count)});
  }
  result.summary = summary(status);
  return result;
}

v1::Summary Run::summary(const std::string& status) const {
  v1::Summary s;
  s.set_status(status);
  describe(s);
  if (state_.series.empty()) {
    s.set_normal_stress_pa(plan_.normal_stress_pa);
    s.set_inertial_number(plan_.inertial_number);
    if (plan_.reduced_pressure) s.set_reduced_pressure(*plan_.reduced_pressure);
    return s;
  }
  summarize_state(summarize_steady_flow(s), s);
  if (quote_) summarize_accuracy(s);
  return s;
}

void Run::describe(v1::Summary& s) const {
  s.set_scene_name(plan_.name);
  s.set_particles(plan_.engine.grains.count);
  s.set_steps(state_.shear_steps);
  s.set_strain(engine_->clock().strain);
  s.set_wall_s(state_.prep_wall_s + state_.shear_wall_s);
  s.set_prep_wall_s(state_.prep_wall_s);
  s.set_cpu_s(state_.cpu_s + run_cpu_s(options_.threads) - cpu_at_start_);
  s.set_particle_steps_per_s(state_.shear_wall_s > 0 ? plan_.engine.grains.count *
                                                           state_.shear_steps / state_.shear_wall_s
                                                     : 0);
  for (const auto& name : engine_->effect_names()) s.add_effects(name);
  s.set_kappa(plan_.kappa);
  s.set_timestep_s(plan_.timestep_s);
  s.set_timestep_fraction(plan_.timestep_fraction);
  s.set_seed(plan_.seed);
  s.set_threads(static_cast<std::uint32_t>(std::max(1, options_.threads)));
  s.set_engine_version(MENISCUS_ENGINE_VERSION);
  s.set_young_modulus_pa(plan_.engine.contact.young_modulus_pa);
  s.set_shear_rate_per_s(plan_.shear_rate_per_s);
  s.set_max_overlap_over_d(state_.max_overlap_over_d);
  s.set_preparation_solid_fraction(state_.preparation_solid_fraction);
  if (plan_.capillary_force_n) s.set_capillary_force_n(*plan_.capillary_force_n);
  if (plan_.rupture_distance_m)
    s.set_rupture_distance_over_d(*plan_.rupture_distance_m / plan_.engine.grains.diameter_m);
  if (const dem::EnergyReport e = engine_->energy(); e.audited && state_.shearing) {
    const double change = e.stored_j() - state_.stored_energy_at_shear_start_j;
    s.set_energy_boundary_work_j(e.boundary_work_j);
    s.set_energy_dissipated_j(e.dissipated_j);
    s.set_energy_stored_change_j(change);
    s.set_energy_balance_error(std::abs(e.boundary_work_j - e.dissipated_j - change) /
                               std::abs(e.boundary_work_j));
  }
}

double Run::summarize_steady_flow(v1::Summary& s) const {
  const auto& series = state_.series;
  const auto& ex = state_.extras;
  const std::size_t n = series.size();
  auto column = [&](auto get) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = get(i);
    return v;
  };
  const auto strain = column([&](std::size_t i) { return series[i].strain; });
  const auto mu = column([&](std::size_t i) { return series[i].mu_eff; });
  const auto phi = column([&](std::size_t i) { return series[i].solid_fraction; });
  // Without a steady window the second half of the series is averaged.
  std::size_t first = n / 2;
  if (n >= 2) {
    const auto window = rheology::find_steady_window(strain, {mu, phi});
    s.set_steady_state_found(window.has_value());
    if (window) first = window->first;
  }
  s.set_steady_from_strain(series[first].strain);
  s.set_steady_samples(static_cast<double>(n - first));
  if (plan_.morphology && state_.morphology.size() == n) {
    *s.mutable_morphology() = summarize_morphology(std::span(state_.morphology).subspan(first),
                                                   plan_.engine.grains.count);
  }
  auto stat = [&](const std::vector<double>& v) {
    const std::span<const double> tail(v.data() + first, n - first);
    if (tail.size() < 2) return rheology::Statistic{tail[0], 0, 0, 1, 1};
    return rheology::block_statistic(tail, std::min<std::size_t>(10, tail.size()));
  };
  const auto mu_stat = stat(mu), phi_stat = stat(phi);
  s.set_mu_eff(mu_stat.mean);
  s.set_mu_eff_err(mu_stat.standard_error);
  s.set_mu_eff_std(mu_stat.standard_deviation);
  s.set_solid_fraction(phi_stat.mean);
  s.set_solid_fraction_err(phi_stat.standard_error);
  s.set_solid_fraction_std(phi_stat.standard_deviation);
  auto mean_of = [&](auto get) {
    double sum = 0;
    for (std::size_t i = first; i < n; ++i) sum += get(i);
    return sum / (n - first);
  };
  s.set_coordination(mean_of([&](std::size_t i) { return series[i].coordination; }));
  s.set_coordination_non_rattlers(
      mean_of([&](std::size_t i) { return ex[i].coordination_non_rattlers; }));
  s.set_pairs_per_particle(mean_of([&](std::size_t i) { return ex[i].pairs_per_grain; }));
  const double sigma_yy = mean_of([&](std::size_t i) { return series[i].normal_stress_pa; });
  const double sigma_xx = mean_of([&](std::size_t i) { return ex[i].sigma_xx_pa; });
  const double sigma_zz = mean_of([&](std::size_t i) { return ex[i].sigma_zz_pa; });
  s.set_measured_normal_stress_pa(sigma_yy);
  s.set_shear_stress_pa(mean_of([&](std::size_t i) { return series[i].shear_stress_pa; }));
  s.set_normal_stress_difference_1_pa(sigma_xx - sigma_yy);
  s.set_normal_stress_difference_2_pa(sigma_yy - sigma_zz);
  s.set_cell_height_m(mean_of([&](std::size_t i) { return series[i].cell_height_m; }));
  if (plan_.engine.effects.has<dem::Capillary>())
    s.set_bridges_per_particle(mean_of([&](std::size_t i) { return ex[i].bridges_per_grain; }));
  return sigma_yy;
}

// The state: imposed in pressure mode; from the measured sigma_yy at constant volume. The formulas
// are evaluated unchecked because a measured stress may be <= 0 (a cohesive packing in tension):
// then I is reported as 0 and P* keeps the sign of the stress.
void Run::summarize_state(double measured_normal_stress_pa, v1::Summary& s) const {
  const double d = plan_.engine.grains.diameter_m;
  const double sigma = plan_.constant_volume ? measured_normal_stress_pa : plan_.normal_stress_pa;
  s.set_normal_stress_pa(sigma);
  s.set_inertial_number(sigma > 0 ? formulas::inertial_number(plan_.shear_rate_per_s, d, sigma,
                                                              plan_.engine.grains.density_kg_m3)
                                  : 0);
  if (plan_.capillary_force_n)
    s.set_reduced_pressure(formulas::reduced_pressure(sigma, d, *plan_.capillary_force_n));
}

void Run::summarize_accuracy(v1::Summary& s) const {
  bool met = true;
  if (quote_->has_target_mu_eff_abs()) {
    s.set_target_mu_eff_abs(quote_->target_mu_eff_abs());
    met = met && s.mu_eff_err() <= quote_->target_mu_eff_abs();
  }
  if (quote_->has_target_solid_fraction_abs()) {
    s.set_target_solid_fraction_abs(quote_->target_solid_fraction_abs());
    met = met && s.solid_fraction_err() <= quote_->target_solid_fraction_abs();
  }
  s.set_accuracy_met(met && s.steady_state_found());
  s.set_predicted_cpu_s(quote_->predicted_cpu_s());
  s.set_predicted_mu_eff_err(quote_->predicted_mu_eff_err());
  s.set_predicted_solid_fraction_err(quote_->predicted_solid_fraction_err());
  s.set_planned_strain(plan_.strain);
}

}  // namespace

RunResult run_scene(const v1::Scene& scene, const RunOptions& options) {
  Run run(scene, options);
  return run.execute();
}

}  // namespace meniscus::runner
