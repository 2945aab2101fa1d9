#include "run_ingest.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/experiment/block_steady_state.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/storage/run_store.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::uint32_t kDefaultListLimit = 1000;
constexpr std::size_t kMaxSamplesPerRequest = 100000;
// run/<id>/sample is for dashboards: a few per second is plenty, and PUB would drop the rest.
constexpr std::chrono::milliseconds kSampleEventInterval{200};

std::string run_topic(std::uint64_t run_id, const char* what) {
  return "run/" + std::to_string(run_id) + "/" + what;
}

std::optional<v1::RunSeriesPoint> derive(const rheology::AnnularCell& cell,
                                         const rheology::GranularSample& sample,
                                         const v1::RunSample& raw) {
  const rheology::RheometerReading reading{.torque_nm = raw.torque_nm(),
                                           .normal_force_n = raw.normal_force_n(),
                                           .gap_m = raw.gap_m(),
                                           .angular_velocity_rad_s = raw.rotation_rad_s(),
                                           .angle_rad = raw.deflection_angle_rad()};
  try {
    const auto d = rheology::derive_reading(cell, sample, reading);
    if (!std::isfinite(d.mu_eff) || !std::isfinite(d.solid_fraction) ||
        !std::isfinite(d.shear_strain)) {
      return std::nullopt;
    }
    v1::RunSeriesPoint point;
    point.set_seq(raw.seq());
    point.set_block(raw.block());
    point.set_time_s(raw.time_s());
    point.set_shear_stress_pa(d.shear_stress_pa);
    point.set_normal_stress_pa(d.normal_stress_pa);
    point.set_shear_rate_per_s(d.shear_rate_per_s);
    point.set_strain(d.shear_strain);
    point.set_solid_fraction(d.solid_fraction);
    point.set_mu_eff(d.mu_eff);
    point.set_inertial_number(d.inertial_number);
    if (d.reduced_pressure) point.set_reduced_pressure(*d.reduced_pressure);
    point.set_torque_nm(raw.torque_nm());
    point.set_normal_force_n(raw.normal_force_n());
    point.set_gap_m(raw.gap_m());
    return point;
  } catch (const InputError&) {
    return std::nullopt;  // kept as a raw sample; it has no rheology (a zero gap, say)
  }
}

}  // namespace

RunIngest::RunIngest(const std::string& db_path, storage::Writer& writer, EventPublisher* events)
    : writer_(writer), events_(events), reader_(storage::Database::open(db_path)) {}

v1::ExperimentRun RunIngest::require_run(std::uint64_t run_id) {
  check_row_id(run_id, "run", "run_id");
  auto run = storage::RunStore(reader_).find_run(run_id);
  if (!run) throw Refusal(v1::Error::NOT_FOUND, "no run " + std::to_string(run_id), "run_id");
  return *std::move(run);
}

RunIngest::RunContext& RunIngest::context(std::uint64_t run_id) {
  if (auto found = runs_.find(run_id); found != runs_.end()) return found->second;
  const v1::ExperimentRun run = require_run(run_id);
  RunContext context;
  context.cell = experiment::to_annular_cell(run.cell());
  context.sample = experiment::to_granular_sample(run.sample());
  context.acquiring = run.state() == v1::RUN_STATE_ACQUIRING;
  context.owner = run.client();
  return runs_.emplace(run_id, context).first->second;
}

v1::OpenRunReply RunIngest::open_run(const v1::OpenRun& open, const std::string& request_id,
                                     const std::string& client) {
  if (request_id.empty()) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, "an OpenRun needs a request_id", "request_id");
  }
  try {
    experiment::validate_cell(open.cell(), "cell");
    experiment::validate_sample(open.sample(), "sample");
  } catch (const InputError& e) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, e.what(), e.field());
  }
  storage::NewRun run{request_id, client, open};
  const auto opened =
      writer_.run([&](storage::Database& db) { return storage::RunStore(db).open_run(run); });
  if (!opened.duplicate) {
    spdlog::info("run {} opened by {}: {} ({}, operator {})", opened.run_id, client, open.file(),
                 open.format(), open.operator_name());
  }
  v1::OpenRunReply reply;
  *reply.mutable_run() = require_run(opened.run_id);
  reply.set_duplicate(opened.duplicate);
  return reply;
}

v1::Ack RunIngest::append(const v1::AppendSamples& append, const Caller& caller) {
  RunContext& run = context(append.run_id());
  require_owner(caller, run.owner, "run " + std::to_string(append.run_id()));
  if (!run.acquiring) {
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  "run " + std::to_string(append.run_id()) + " is no longer acquiring", "run_id");
  }
  if (static_cast<std::size_t>(append.samples_size()) > kMaxSamplesPerRequest) {
    throw Refusal(v1::Error::LIMIT_EXCEEDED,
                  "at most " + std::to_string(kMaxSamplesPerRequest) + " samples a request",
                  "samples");
  }
  std::vector<v1::RunBlock> blocks(append.blocks().begin(), append.blocks().end());
  std::vector<storage::IngestedSample> samples;
  samples.reserve(static_cast<std::size_t>(append.samples_size()));
  for (const auto& raw : append.samples()) {
    if (raw.seq() == 0) {
      throw Refusal(v1::Error::INVALID_ARGUMENT, "sequence numbers start at 1", "seq");
    }
    samples.push_back({raw, derive(run.cell, run.sample, raw)});
  }
  const auto outcome = writer_.run([&](storage::Database& db) {
    return storage::RunStore(db).append(append.run_id(), blocks, samples);
  });
  for (const auto& block : blocks) run.blocks.name_block(block.index(), block.name());
  for (const auto& sample : samples) run.blocks.add(sample);
  v1::Ack ack;
  ack.set_run_id(append.run_id());
  ack.set_acked_seq(outcome.acked_seq);
  ack.set_stored(outcome.stored);
  ack.set_duplicates(outcome.duplicates);

  const auto now = std::chrono::steady_clock::now();
  if (events_ != nullptr && !samples.empty() && samples.back().derived &&
      now - run.last_sample_event >= kSampleEventInterval) {
    run.last_sample_event = now;
    v1::Event event;
    event.mutable_run_sample()->set_run_id(append.run_id());
    *event.mutable_run_sample()->mutable_point() = *samples.back().derived;
    event.mutable_run_sample()->set_points(outcome.acked_seq);
    events_->publish(run_topic(append.run_id(), "sample"), std::move(event));
  }
  // Sample acked_seq in block k means the blocks before it are complete (the file is in order;
  // a batch that overtook a lost one does not count until the gap is filled).
  if (outcome.acked_block > 0) {
    analyse_blocks(append.run_id(), outcome.acked_block);
    run.blocks.drop_before(outcome.acked_block);
  }
  return ack;
}

std::vector<v1::BlockSteadyState> RunIngest::analyse_blocks(
    std::uint64_t run_id, std::optional<std::uint32_t> below_block) {
  RunContext& run = context(run_id);
  const bool dry = run.sample.surface_tension_n_m <= 0;
  std::vector<v1::BlockSteadyState> stored;
  for (const std::uint32_t block :
       storage::RunStore(reader_).unanalysed_blocks(run_id, below_block)) {
    storage::RunStore store(reader_);
    auto cached = run.blocks.take(block, store.block_seq_range(run_id, block));
    storage::BlockSeries series = cached ? *std::move(cached) : store.block_series(run_id, block);
    experiment::DerivedSeries derived;
    derived.time_s = std::move(series.time_s);
    derived.strain = std::move(series.strain);
    derived.mu_eff = std::move(series.mu_eff);
    derived.solid_fraction = std::move(series.solid_fraction);
    derived.inertial_number = std::move(series.inertial_number);
    derived.reduced_pressure = std::move(series.reduced_pressure);
    derived.shear_rate_per_s = std::move(series.shear_rate_per_s);
    derived.normal_stress_pa = std::move(series.normal_stress_pa);
    derived.shear_stress_pa = std::move(series.shear_stress_pa);
    derived.gap_m = std::move(series.gap_m);
    derived.torque_nm = std::move(series.torque_nm);
    const auto result = experiment::analyse_block(derived, dry);
    v1::BlockSteadyState steady;
    steady.set_run_id(run_id);
    steady.set_block(block);
    steady.set_block_name(series.name);
    if (result.steady) *steady.mutable_steady() = *result.steady;
    steady.set_note(result.note);
    const std::int64_t id = writer_.run([&](storage::Database& db) {
      return storage::RunStore(db).store_block_steady_state(steady);
    });
    steady.set_steady_state_id(static_cast<std::uint64_t>(id));
    if (result.steady) {
      spdlog::info("run {} block {} '{}': steady mu_eff = {:.4f} ± {:.4f}, phi = {:.4f}", run_id,
                   block, series.name, result.steady->mu_eff(), result.steady->mu_eff_err(),
                   result.steady->solid_fraction());
      if (events_ != nullptr) {
        v1::Event event;
        *event.mutable_run_steady()->mutable_steady() = steady;
        events_->publish(run_topic(run_id, "steady"), std::move(event));
      }
      for (SteadyStateObserver* observer : observers_) {
        try {
          observer->on_experiment_steady_state(steady);
        } catch (const std::exception& e) {
          spdlog::error("run {} block {}: steady-state observer: {}", run_id, block, e.what());
        }
      }
    } else {
      spdlog::info("run {} block {} '{}': no steady state ({})", run_id, block, series.name,
                   result.note);
    }
    stored.push_back(std::move(steady));
  }
  return stored;
}

v1::FinishRunReply RunIngest::finish_run(const v1::FinishRun& finish, const Caller& caller) {
  const v1::ExperimentRun run = require_run(finish.run_id());
  require_owner(caller, run.client(), "run " + std::to_string(run.id()));
  v1::FinishRunReply reply;
  if (run.state() != v1::RUN_STATE_ACQUIRING) {  // a resent FinishRun: answer as the first time
    *reply.mutable_run() = run;
    for (auto& block : storage::RunStore(reader_).block_steady_states(run.id())) {
      *reply.add_steady_states() = std::move(block);
    }
    return reply;
  }
  if (finish.abort()) {
    writer_.run([&](storage::Database& db) {
      storage::RunStore(db).finish_run(run.id(), v1::RUN_STATE_ABORTED, finish.message(),
                                       finish.file_sha256());
    });
    spdlog::warn("run {} aborted by {}: {}", run.id(), caller.name, printable(finish.message()));
  } else {
    if (run.highest_seq() != finish.total_samples()) {
      throw Refusal(v1::Error::INVALID_ARGUMENT,
                    "run " + std::to_string(run.id()) + " holds samples 1.." +
                        std::to_string(run.highest_seq()) + " without a gap, not 1.." +
                        std::to_string(finish.total_samples()),
                    "total_samples");
    }
    analyse_blocks(run.id(), std::nullopt);
    writer_.run([&](storage::Database& db) {
      storage::RunStore(db).finish_run(run.id(), v1::RUN_STATE_FINISHED, "", finish.file_sha256());
    });
    spdlog::info("run {} finished: {} samples", run.id(), finish.total_samples());
  }
  if (auto found = runs_.find(run.id()); found != runs_.end()) {
    found->second.acquiring = false;
    found->second.blocks.clear();
  }
  *reply.mutable_run() = require_run(run.id());
  for (auto& block : storage::RunStore(reader_).block_steady_states(run.id())) {
    *reply.add_steady_states() = std::move(block);
  }
  return reply;
}

v1::ListRunsReply RunIngest::list_runs(const v1::ListRuns& list) {
  v1::ListRunsReply reply;
  const std::uint32_t limit =
      list.limit() == 0 ? kDefaultListLimit : std::min(list.limit(), 10000u);
  for (auto& run : storage::RunStore(reader_).list_runs(limit)) *reply.add_runs() = std::move(run);
  return reply;
}

v1::GetRunSteadyReply RunIngest::get_run_steady(const v1::GetRunSteady& get) {
  v1::GetRunSteadyReply reply;
  *reply.mutable_run() = require_run(get.run_id());
  for (auto& block : storage::RunStore(reader_).block_steady_states(get.run_id())) {
    *reply.add_blocks() = std::move(block);
  }
  return reply;
}

v1::GetRunSeriesReply RunIngest::get_run_series(const v1::GetRunSeries& get) {
  v1::GetRunSeriesReply reply;
  *reply.mutable_run() = require_run(get.run_id());
  std::uint64_t total = 0;
  for (auto& point : storage::RunStore(reader_).series(get.run_id(), get.max_points(), total)) {
    *reply.add_points() = std::move(point);
  }
  reply.set_total_points(total);
  return reply;
}

}  // namespace meniscus::daemon
