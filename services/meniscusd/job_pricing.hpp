#pragma once
// A job's cost model, as both executors and the calibration need it: the model its accuracy
// target was resolved with at submission (stored model or shipped one, with the CPU costs of the
// calibration fixed with the job), so that every run and resume of it plans the configuration
// checked at submission; what that configuration costs on the machine that runs it now; and how
// its measured CPU time refines that machine's calibration.
#include <optional>
#include <stdexcept>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/bus.pb.h"
#include "meniscus/v1/result.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::daemon {

// The stored model a job names is gone: the job cannot be planned as it was submitted.
class JobModelMissing : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the job's model and calibration on `db`; throws JobModelMissing.
v1::CostAndErrorModel submitted_model(storage::Database& db, const v1::Job& job);

// The scene as it runs: its accuracy target resolved with `submitted`, or as given.
v1::Scene concrete_scene(const v1::Scene& scene, const v1::CostAndErrorModel& submitted);

// The CPU seconds the job's configuration is predicted to take where `current` was measured
// (nullopt: with the submitted model's own costs). For a Slurm time limit.
double predicted_job_cpu_s(const v1::Scene& scene, const v1::CostAndErrorModel& submitted,
                           const std::optional<v1::CostCalibration>& current);

// Folds a finished job into `calibration` (accuracy::fold_in_job): its measured CPU time against
// the calibration's prediction for the configuration that ran, at the grains and strain of its
// summary (a targeted run may have extended its strain).
void refine_with_job(v1::CostCalibration& calibration, const v1::Scene& scene,
                     const v1::CostAndErrorModel& submitted, const v1::Summary& summary);

}  // namespace meniscus::daemon
