#pragma once
// The cost calibration of the machine this daemon's jobs run on (this host, or the Slurm
// partition): read from the database at start, measured in the background when there is none
// (the runner's benchmark here, or as a Slurm job: slurm_calibration.hpp), and refined by the
// measured CPU time of every job that finishes there. Quotes and submits are priced with it
// (AccuracyModels); until it is measured they are priced with this host's cached calibration
// (`meniscus calibrate`, local executor only) or the shipped coefficients, and say so.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "daemon_config.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/result.pb.h"

namespace meniscus::daemon {

// Measures a calibration: returns it, throws with the reason it failed, or throws
// runner::CalibrationStopped once `stop_requested` is true (the daemon stops).
using CalibrationMeasurement =
    std::function<v1::CostCalibration(const std::function<bool()>& stop_requested)>;

// The runner's benchmark on a thread of this process.
CalibrationMeasurement benchmark_here();

// The calibration that prices jobs now, and the line quotes show for it (Quote.calibration).
struct CalibrationInUse {
  std::optional<v1::CostCalibration> calibration;  // nullopt: the shipped coefficients
  std::string label;
};

// The machine a daemon's calibration is kept for: "slurm:<partition>" ("slurm:default" without
// --slurm-partition) with the Slurm executor, else this host's name.
std::string calibration_machine(const DaemonConfig& config);

class MachineCalibration {
 public:
  MachineCalibration(const DaemonConfig& config, storage::Writer& writer,
                     CalibrationMeasurement measure);
  MachineCalibration(const MachineCalibration&) = delete;
  MachineCalibration& operator=(const MachineCalibration&) = delete;
  ~MachineCalibration();  // stop()

  // Reads the stored calibration; starts measuring when there is none (unless --calibrate off).
  void start();
  // Ends a measurement still running (the next start measures again). Before the writer stops.
  void stop();

  const std::string& machine() const { return machine_; }
  CalibrationInUse in_use() const;

  // A job done on this machine: its CPU time refines the stored calibration, through the writer.
  void fold_in(std::uint64_t job_id, const v1::Summary& summary);

 private:
  void measure();

  const DaemonConfig& config_;
  const std::string machine_;
  // False when a local job's CPU time includes other jobs' (RUSAGE_SELF of a multi-threaded job
  // while other workers run): such times would misprice the machine.
  const bool jobs_measure_their_own_cpu_;
  storage::Writer& writer_;
  CalibrationMeasurement measure_;

  mutable std::mutex mutex_;  // the three below
  std::optional<v1::CostCalibration> stored_;
  std::optional<v1::CostCalibration> cached_;  // this host's cache, while none is stored
  std::string note_;                           // why none is stored
  std::atomic<bool> stopping_{false};
  std::thread measurer_;
};

}  // namespace meniscus::daemon
