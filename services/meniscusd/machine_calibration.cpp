#include "machine_calibration.hpp"

#include <spdlog/spdlog.h>

#include "job_pricing.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/runner/calibrate.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/calibration_store.hpp"
#include "meniscus/storage/job_store.hpp"

namespace meniscus::daemon {
namespace {

bool runs_on_slurm(const DaemonConfig& config) {
  return config.executor == "slurm";
}

// The cache of `meniscus calibrate` on this host, when it was measured here.
std::optional<v1::CostCalibration> this_hosts_cache() {
  try {
    return accuracy::load_this_machines_calibration().calibration;
  } catch (const std::exception& e) {
    spdlog::warn("cost calibration cache ignored: {}", e.what());
    return std::nullopt;
  }
}

}  // namespace

CalibrationMeasurement benchmark_here() {
  return [](const std::function<bool()>& stop_requested) {
    return runner::measure_cost_calibration(
        accuracy::default_model(),
        [](const std::string& label, double cpu_s) {
          spdlog::debug("cost calibration benchmark: {} {:.2f} CPU s", label, cpu_s);
        },
        stop_requested);
  };
}

std::string calibration_machine(const DaemonConfig& config) {
  if (!runs_on_slurm(config)) return accuracy::this_machine().machine;
  return "slurm:" +
         (config.slurm.partition.empty() ? std::string("default") : config.slurm.partition);
}

MachineCalibration::MachineCalibration(const DaemonConfig& config, storage::Writer& writer,
                                       CalibrationMeasurement measure)
    : config_(config),
      machine_(calibration_machine(config)),
      jobs_measure_their_own_cpu_(runs_on_slurm(config) || config.threads_per_job == 1 ||
                                  config.workers == 1),
      writer_(writer),
      measure_(std::move(measure)) {}

MachineCalibration::~MachineCalibration() {
  stop();
}

void MachineCalibration::start() {
  auto stored = writer_.run(
      [this](storage::Database& db) { return storage::CalibrationStore(db).find(machine_); });
  // A host keeps its name across a processor change; its old costs would misprice it.
  if (stored && !runs_on_slurm(config_) &&
      stored->cpu_model() != accuracy::this_machine().cpu_model) {
    spdlog::info("the stored cost calibration of {} was measured on a {}: measuring again",
                 machine_, stored->cpu_model());
    stored.reset();
  }
  if (!jobs_measure_their_own_cpu_) {
    spdlog::info(
        "jobs' CPU times include each other's ({} workers of {} threads): they do not refine the "
        "cost calibration",
        config_.workers, config_.threads_per_job);
  }
  std::lock_guard lock(mutex_);
  if (stored) {
    stored_ = std::move(stored);
    spdlog::info("cost calibration: {}", accuracy::describe(*stored_));
    return;
  }
  if (!runs_on_slurm(config_)) cached_ = this_hosts_cache();
  if (config_.calibrate == "off") {
    note_ = "no calibration of " + machine_ + " stored, and --calibrate off";
    return;
  }
  note_ = "meniscusd is measuring the calibration of " + machine_;
  spdlog::info("no cost calibration of {} stored: measuring it in the background", machine_);
  measurer_ = std::thread([this] { measure(); });
}

void MachineCalibration::stop() {
  stopping_ = true;
  if (measurer_.joinable()) measurer_.join();
}

void MachineCalibration::measure() {
  try {
    v1::CostCalibration calibration = measure_([this] { return stopping_.load(); });
    calibration.set_machine(machine_);  // a Slurm node names itself; the partition is the key
    writer_.run([&](storage::Database& db) { storage::CalibrationStore(db).save(calibration); });
    spdlog::info("cost calibration measured ({:.1f} CPU s of benchmark): {}",
                 calibration.benchmark_cpu_s(), accuracy::describe(calibration));
    std::lock_guard lock(mutex_);
    stored_ = std::move(calibration);
  } catch (const runner::CalibrationStopped&) {
    spdlog::info("cost calibration of {} stopped with meniscusd; measured at the next start",
                 machine_);
  } catch (const std::exception& e) {
    spdlog::warn("measuring the cost calibration of {} failed: {}", machine_, e.what());
    std::lock_guard lock(mutex_);
    note_ = "measuring the calibration of " + machine_ + " failed: " + e.what();
  }
}

CalibrationInUse MachineCalibration::in_use() const {
  std::lock_guard lock(mutex_);
  if (stored_) return {stored_, accuracy::describe(*stored_)};
  if (cached_)
    return {cached_, accuracy::describe(*cached_) + " (cached on this host; " + note_ + ")"};
  return {std::nullopt, "shipped coefficients (" + note_ + ")"};
}

void MachineCalibration::fold_in(std::uint64_t job_id, const v1::Summary& summary) {
  if (!jobs_measure_their_own_cpu_) return;
  {
    std::lock_guard lock(mutex_);
    if (!stored_) return;  // still being measured: nothing to refine
  }
  try {
    const auto refined =
        writer_.run([&](storage::Database& db) -> std::optional<v1::CostCalibration> {
          storage::CalibrationStore calibrations(db);
          auto calibration = calibrations.find(machine_);
          if (!calibration) return std::nullopt;
          storage::JobStore jobs(db);
          const auto job = jobs.find_job(job_id);
          const auto scene_json = jobs.scene_json(job_id);
          if (!job || !scene_json) return std::nullopt;
          refine_with_job(*calibration, scene::parse_scene_json(*scene_json, "job scene"),
                          submitted_model(db, *job), summary);
          calibrations.save(*calibration);
          return calibration;
        });
    if (!refined) return;
    spdlog::debug("job {} refined the cost calibration: {}", job_id, accuracy::describe(*refined));
    std::lock_guard lock(mutex_);
    stored_ = *refined;
  } catch (const std::exception& e) {
    spdlog::warn("job {}: the cost calibration was not refined: {}", job_id, e.what());
  }
}

}  // namespace meniscus::daemon
