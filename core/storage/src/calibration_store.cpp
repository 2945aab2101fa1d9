#include "meniscus/storage/calibration_store.hpp"

#include "meniscus/storage/job_store.hpp"
#include "stored_json.hpp"

namespace meniscus::storage {

std::optional<v1::CostCalibration> CalibrationStore::find(const std::string& machine) {
  Statement statement =
      db_.prepare("SELECT calibration_json FROM cost_calibrations WHERE machine = ?");
  statement.bind(1, machine);
  if (!statement.step()) return std::nullopt;
  return stored_message<v1::CostCalibration>(statement.column_text(0), "stored calibration");
}

void CalibrationStore::save(const v1::CostCalibration& calibration) {
  db_.prepare(
         "INSERT INTO cost_calibrations (machine, calibration_json, updated_unix_ms) "
         "VALUES (?1, ?2, ?3) ON CONFLICT (machine) DO UPDATE SET "
         "calibration_json = ?2, updated_unix_ms = ?3")
      .bind_all(calibration.machine(), proto::to_json(calibration), now_unix_ms())
      .run();
}

std::optional<v1::CostCalibration> CalibrationStore::of_job(std::uint64_t job_id) {
  Statement statement = db_.prepare("SELECT cost_calibration_json FROM jobs WHERE job_id = ?");
  statement.bind(1, job_id);
  if (!statement.step()) return std::nullopt;
  const std::string json = statement.column_text(0);
  if (json.empty()) return std::nullopt;
  return stored_message<v1::CostCalibration>(json, "the job's calibration");
}

}  // namespace meniscus::storage
