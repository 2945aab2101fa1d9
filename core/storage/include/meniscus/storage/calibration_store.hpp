#pragma once
// Typed access to the cost calibrations (table cost_calibrations): one per machine that runs
// jobs, keyed by CostCalibration.machine (a host name, or "slurm:<partition>"), and the one a
// job's accuracy target was priced with at submission (jobs.cost_calibration_json). Same
// conventions as JobStore: writes on the writer thread, reads on a connection of their own.
#include <cstdint>
#include <optional>
#include <string>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/accuracy.pb.h"

namespace meniscus::storage {

class CalibrationStore {
 public:
  explicit CalibrationStore(Database& db) : db_(db) {}

  // nullopt: none measured for this machine yet.
  std::optional<v1::CostCalibration> find(const std::string& machine);
  // Stores the calibration of calibration.machine(), replacing the one stored before.
  void save(const v1::CostCalibration& calibration);

  // The calibration fixed with the job at submission; nullopt: none (the shipped coefficients
  // priced it, or it was submitted before calibrations were kept), or no such job.
  std::optional<v1::CostCalibration> of_job(std::uint64_t job_id);

 private:
  Database& db_;
};

}  // namespace meniscus::storage
