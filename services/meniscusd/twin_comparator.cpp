#include "twin_comparator.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "meniscus/accuracy/model.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/storage/accuracy_model_store.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/run_store.hpp"
#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/stored_points.hpp"

namespace meniscus::daemon {
namespace {

using Clock = std::chrono::steady_clock;

std::string compare_topic(std::uint64_t run_id) {
  return "compare/" + std::to_string(run_id);
}

twin::SteadyPoint experiment_point(const v1::BlockSteadyState& block, const v1::Sample& sample) {
  const v1::SteadyState& s = block.steady();
  twin::SteadyPoint p;
  p.source = twin::Source::kExperiment;
  p.owner_id = block.run_id();
  p.steady_state_id = static_cast<std::int64_t>(block.steady_state_id());
  p.block = block.block_name().empty() ? std::to_string(block.block()) : block.block_name();
  p.material = twin::material_of(twin::sample_description(sample));
  p.material_name = sample.name();
  p.inertial_number = s.inertial_number();
  if (!s.dry() && p.material.wet()) p.reduced_pressure = s.reduced_pressure();
  p.mu_eff = {s.mu_eff(), s.mu_eff_err()};
  p.solid_fraction = {s.solid_fraction(), s.solid_fraction_err()};
  p.mu_eff_systematic = s.mu_eff_systematic();
  p.solid_fraction_systematic = s.solid_fraction_systematic();
  return p;
}

// The state an auto-simulation job was submitted for, read back from its scene.
std::optional<twin::SteadyPoint> target_of(const std::string& scene_json) {
  v1::Scene scene;
  if (!proto::from_json(scene_json, scene, proto::UnknownFields::kRejected).ok())
    return std::nullopt;
  twin::SteadyPoint point;
  point.material = twin::material_of(scene);
  point.inertial_number = scene.shear().inertial_number();
  if (scene.shear().has_reduced_pressure())
    point.reduced_pressure = scene.shear().reduced_pressure();
  return point;
}

}  // namespace

twin::MatchTolerances match_tolerances(const DaemonConfig& config) {
  twin::MatchTolerances t;
  t.friction_abs = config.match_friction_abs;
  t.diameter_rel = config.match_diameter_rel;
  t.density_rel = config.match_density_rel;
  t.liquid_content_rel = config.match_liquid_content_rel;
  t.surface_tension_rel = config.match_surface_tension_rel;
  t.reduced_pressure_rel = config.match_reduced_pressure_rel;
  t.inertial_number_rel = config.match_inertial_number_rel;
  t.max_bracket_ratio = config.match_max_bracket_ratio;
  return t;
}

TwinComparator::TwinComparator(const DaemonConfig& config, storage::Writer& writer,
                               EventPublisher& events, Submit submit)
    : config_(config),
      writer_(writer),
      events_(events),
      submit_(std::move(submit)),
      tolerances_(match_tolerances(config)),
      auto_preset_(twin::parse_accuracy_preset(config.auto_simulate)),
      reader_(storage::Database::open(config.db_path)) {}

void TwinComparator::on_experiment_steady_state(const v1::BlockSteadyState& steady) {
  if (!steady.has_steady()) return;
  const auto started = Clock::now();
  std::lock_guard lock(mutex_);
  const std::string sample_json = storage::RunStore(reader_).sample_json(steady.run_id());
  v1::Sample sample;
  try {
    sample = twin::parse_sample_json(sample_json);
  } catch (const std::exception& e) {
    spdlog::warn("run {}: no comparison, its sample cannot be read: {}", steady.run_id(), e.what());
    return;
  }
  v1::BlockSteadyState with_budget = steady;
  std::string problem;
  twin::add_experiment_systematic(reader_, steady.run_id(), *with_budget.mutable_steady(),
                                  &problem);
  if (!problem.empty())
    spdlog::warn("run {}: no systematic uncertainty, its cell or sample cannot be read: {}",
                 steady.run_id(), problem);
  const twin::SteadyPoint experiment = experiment_point(with_budget, sample);
  if (const auto compared = compare_and_publish(experiment)) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
    spdlog::info(
        "run {} block {}: mu_eff {:.4f} (experiment) vs {:.4f} ({} simulation), z = {:+.2f}; "
        "{:.1f} ms",
        steady.run_id(), experiment.block, compared->experiment().mu_eff(),
        compared->simulation().mu_eff(), compared->simulation_source(), compared->z_mu_eff(), ms);
    return;
  }
  maybe_auto_simulate(experiment, steady);
}

std::optional<v1::Comparison> TwinComparator::compare_and_publish(
    const twin::SteadyPoint& experiment) {
  storage::SteadyStateFilter filter;
  filter.source = "simulation";
  const auto rows = storage::TwinStore(reader_).steady_states(filter);
  auto simulations = twin::steady_points(rows);
  // The bias of each run from the model accuracy-targeted scenes are resolved with now (the
  // newest stored, else the shipped one): a run's configuration is in its summary.
  const auto stored_model = storage::AccuracyModelStore(reader_).active();
  const v1::CostAndErrorModel model =
      stored_model ? stored_model->model() : accuracy::default_model();
  for (auto& simulation : simulations) twin::add_simulation_bias(reader_, model, simulation);
  const auto comparison = twin::compare(experiment, simulations, tolerances_);
  if (!comparison) return std::nullopt;
  v1::Comparison message = twin::to_message(*comparison);
  message.set_compared_unix_ms(storage::now_unix_ms());
  const std::uint64_t id = writer_.run(
      [&](storage::Database& db) { return storage::TwinStore(db).insert_comparison(message); });
  message.set_comparison_id(id);
  v1::Event event;
  *event.mutable_comparison() = message;
  events_.publish(compare_topic(experiment.owner_id), std::move(event));
  return message;
}

bool TwinComparator::auto_simulation_pending(const twin::SteadyPoint& experiment) {
  storage::JobStore jobs(reader_);
  storage::JobFilter filter;
  filter.tag = kAutoSimulationTag;
  filter.states = {v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING};
  for (const auto& job : jobs.list_jobs(filter)) {
    const auto scene_json = jobs.scene_json(job.id());
    if (!scene_json) continue;
    const auto target = target_of(*scene_json);
    if (!target) continue;
    if (twin::same_material(experiment.material, target->material, tolerances_) &&
        twin::same_reduced_pressure(experiment.reduced_pressure, target->reduced_pressure,
                                    tolerances_) &&
        std::abs(target->inertial_number / experiment.inertial_number - 1) <=
            tolerances_.inertial_number_rel)
      return true;
  }
  return false;
}

int TwinComparator::cheapest_first_priority(const v1::Scene& scene) {
  v1::Request request;
  *request.mutable_quote_scene()->mutable_scene() = scene;
  const v1::Reply reply = submit_(request);
  if (!reply.has_quote_scene()) return 0;
  // Blocks arrive in log order, often lowest I (the most expensive state) first: a priority that
  // falls with the quoted cost runs the cheap states first among the auto-simulations, so their
  // comparisons arrive as early as they can. Whole CPU seconds keep the order; jobs the user
  // submits at the default priority 0 still come first.
  const double cpu_s = reply.quote_scene().quote().predicted_cpu_s();
  return -static_cast<int>(std::clamp(std::ceil(cpu_s), 0.0, 1e9));
}

void TwinComparator::maybe_auto_simulate(const twin::SteadyPoint& experiment,
                                         const v1::BlockSteadyState& steady) {
  if (!auto_preset_) {
    spdlog::info("run {} block {}: no simulation covers I = {:.3g}{}; auto-simulation is off",
                 experiment.owner_id, experiment.block, experiment.inertial_number,
                 experiment.reduced_pressure
                     ? fmt::format(", P* = {:.3g}", *experiment.reduced_pressure)
                     : std::string(", dry"));
    return;
  }
  if (auto_simulation_pending(experiment)) {
    spdlog::info("run {} block {}: a simulation of this state is already queued",
                 experiment.owner_id, experiment.block);
    return;
  }
  const v1::Sample sample =
      twin::parse_sample_json(storage::RunStore(reader_).sample_json(steady.run_id()));
  twin::TargetState state;
  state.inertial_number = experiment.inertial_number;
  state.reduced_pressure = experiment.reduced_pressure;
  state.normal_stress_pa = steady.steady().normal_stress_pa();
  v1::Request request;
  // One request id per experiment steady state: a resend cannot submit twice.
  request.set_request_id(
      fmt::format("twin-auto/run-{}/steady-{}", experiment.owner_id, steady.steady_state_id()));
  request.set_client("meniscusd-twin");
  auto& submit = *request.mutable_submit_job();
  *submit.mutable_scene() =
      twin::auto_simulation_scene(twin::sample_description(sample), state, *auto_preset_);
  submit.add_tags(kAutoSimulationTag);
  submit.add_tags(fmt::format("run-{}", experiment.owner_id));
  submit.set_priority(cheapest_first_priority(submit.scene()));
  const v1::Reply reply = submit_(request);
  if (reply.has_error()) {
    spdlog::warn("run {} block {}: auto-simulation refused: {}", experiment.owner_id,
                 experiment.block, reply.error().message());
    return;
  }
  spdlog::info("run {} block {}: no simulation covers it; submitted job {} ({})",
               experiment.owner_id, experiment.block, reply.submit_job().job().id(),
               submit.scene().name());
}

void TwinComparator::on_simulation_result(std::uint64_t job_id, const v1::Summary& summary) {
  if (summary.status() != "ok") return;
  std::lock_guard lock(mutex_);
  writer_.run([&](storage::Database& db) {
    return storage::TwinStore(db).insert_simulation_steady_state(job_id, summary);
  });
  storage::TwinStore store(reader_);
  std::set<std::int64_t> compared;
  for (const auto& c : store.comparisons()) compared.insert(c.experiment_steady_state_id());
  storage::SteadyStateFilter filter;
  filter.source = "experiment";
  const auto rows = store.steady_states(filter);
  for (auto& experiment : twin::steady_points(rows)) {
    if (compared.count(experiment.steady_state_id.value_or(0)) != 0) continue;
    twin::add_experiment_systematic(reader_, experiment);
    if (const auto c = compare_and_publish(experiment)) {
      spdlog::info("run {} block {}: compared after job {} finished: z = {:+.2f} ({})",
                   experiment.owner_id, experiment.block, job_id, c->z_mu_eff(),
                   c->simulation_source());
    }
  }
}

void TwinComparator::backfill_simulation_steady_states() {
  std::lock_guard lock(mutex_);
  storage::JobStore jobs(reader_);
  storage::JobFilter filter;
  filter.states = {v1::JOB_STATE_DONE};
  filter.limit = 100000;
  std::set<std::uint64_t> stored;
  storage::SteadyStateFilter simulations;
  simulations.source = "simulation";
  for (const auto& row : storage::TwinStore(reader_).steady_states(simulations))
    stored.insert(row.job_id);
  for (const auto& job : jobs.list_jobs(filter)) {
    if (stored.count(job.id()) != 0) continue;
    const auto summary = jobs.result_summary(job.id());
    if (!summary || summary->status() != "ok") continue;
    writer_.run([&](storage::Database& db) {
      return storage::TwinStore(db).insert_simulation_steady_state(job.id(), *summary);
    });
  }
}

}  // namespace meniscus::daemon
