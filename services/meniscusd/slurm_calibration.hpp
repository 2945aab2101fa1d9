#pragma once
// A Slurm partition's cost calibration, measured where its jobs run: the benchmark as a batch job
// of one CPU (`meniscusd worker --calibrate --job-dir DIR` on a compute node) that writes
// DIR/calibration.json, DIR being SPOOL/calibration-<partition>. The daemon follows it as it
// follows jobs (the folder, then squeue); a daemon stopped meanwhile finds the Slurm job again at
// its next start (DIR/slurm.id), or the calibration it left.
#include "daemon_config.hpp"
#include "machine_calibration.hpp"

namespace meniscus::daemon {

inline constexpr const char* kCalibrationJobName = "meniscus-calibration";

CalibrationMeasurement benchmark_on_slurm(const DaemonConfig& config);

}  // namespace meniscus::daemon
