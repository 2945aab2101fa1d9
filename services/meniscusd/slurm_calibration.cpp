#include "slurm_calibration.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <thread>

#include "job_folder.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/runner/calibrate.hpp"
#include "slurm_commands.hpp"
#include "slurm_executor.hpp"

namespace meniscus::daemon {
namespace {

namespace fs = std::filesystem;

// The benchmark runs on one thread: a job of more CPUs would hold them idle.
SlurmSettings one_cpu(SlurmSettings settings) {
  settings.cpus_per_job = 1;
  return settings;
}

class SlurmBenchmark {
 public:
  explicit SlurmBenchmark(const DaemonConfig& config)
      : config_(config),
        machine_(calibration_machine(config)),
        slurm_(one_cpu(config.slurm)),
        folder_(fs::path(spool_folder(config)) /
                ("calibration-" + machine_.substr(machine_.find(':') + 1))) {}

  v1::CostCalibration measure(const std::function<bool()>& stop_requested) {
    folder_.create();
    std::optional<std::uint64_t> slurm_id;
    if (const auto text = folder_.read(JobFolder::kSlurmId)) slurm_id = parse_sbatch_id(*text);
    if (slurm_id)
      spdlog::info("cost calibration of {}: following Slurm job {}", machine_, *slurm_id);
    int submissions = 0;
    for (;; wait(stop_requested)) {
      if (auto calibration = result()) return *calibration;
      if (slurm_id && still_in_slurm(*slurm_id)) continue;
      if (auto calibration = result()) return *calibration;  // written just before it left
      if (slurm_id)
        spdlog::warn("cost calibration of {}: Slurm job {} ended without a calibration (see {})",
                     machine_, *slurm_id, slurm_output());
      if (submissions == config_.slurm_max_attempts) {
        throw std::runtime_error("the benchmark ran " + std::to_string(submissions) +
                                 " times under Slurm without a calibration; see " + slurm_output());
      }
      slurm_id = submit();
      ++submissions;
    }
  }

 private:
  std::string slurm_output() const { return (folder_.path() / "slurm.out").string(); }

  std::optional<v1::CostCalibration> result() const {
    const auto json = folder_.read(JobFolder::kCalibration);
    if (!json) return std::nullopt;
    auto calibration =
        accuracy::calibration_from_json(*json, folder_.file(JobFolder::kCalibration).string());
    try {
      folder_.remove();  // the daemon stores the calibration next
    } catch (const std::exception& e) {
      spdlog::warn("cost calibration of {}: {}", machine_, e.what());
    }
    return calibration;
  }

  bool still_in_slurm(std::uint64_t slurm_id) const {
    try {
      const auto queue = slurm_.queue({slurm_id});
      const auto entry = queue.find(slurm_id);
      return entry != queue.end() && entry->second.name == kCalibrationJobName &&
             slurm_state_is_active(entry->second.state);
    } catch (const std::exception& e) {
      spdlog::warn("Slurm's queue unreadable: {}", e.what());
      return true;  // the controller may be restarting: look again later
    }
  }

  std::uint64_t submit() const {
    BatchJob batch;
    batch.name = kCalibrationJobName;
    batch.job_dir = folder_.path().string();
    batch.worker_argv = {worker_program(config_), "worker", "--calibrate", "--job-dir",
                         folder_.path().string()};
    batch.time_limit_min = config_.slurm.min_time_limit_min;
    folder_.write(JobFolder::kBatchScript, batch_script(batch, slurm_.settings()));
    const std::uint64_t slurm_id = slurm_.submit(folder_.file(JobFolder::kBatchScript).string());
    folder_.write(JobFolder::kSlurmId, std::to_string(slurm_id) + "\n");
    spdlog::info("cost calibration of {}: the benchmark submitted to Slurm as job {}", machine_,
                 slurm_id);
    return slurm_id;
  }

  void wait(const std::function<bool()>& stop_requested) const {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double>(config_.slurm_poll_interval_s);
    while (std::chrono::steady_clock::now() < until) {
      if (stop_requested()) throw runner::CalibrationStopped();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  const DaemonConfig& config_;
  const std::string machine_;
  const SlurmCommands slurm_;
  const JobFolder folder_;
};

}  // namespace

CalibrationMeasurement benchmark_on_slurm(const DaemonConfig& config) {
  return [&config](const std::function<bool()>& stop_requested) {
    return SlurmBenchmark(config).measure(stop_requested);
  };
}

}  // namespace meniscus::daemon
