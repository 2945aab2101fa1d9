#pragma once
// Cost coefficients measured on the machine that runs the jobs (proto meniscus.v1.CostCalibration).
// A quote, and a Slurm time limit taken from it, must hold where the job runs: the shipped
// coefficients were measured where the dry law runs vectorised with AVX-512, and a machine
// without it runs the same scene several times slower. This file applies a calibration to a
// model, refines it from finished jobs and names the machine; the benchmark that measures one
// runs scenes, so it lives in core/runner (runner/calibrate.hpp).
#include <string>

#include "meniscus/v1/accuracy.pb.h"

namespace meniscus::accuracy {

struct MachineIdentity {
  std::string machine;    // host name
  std::string cpu_model;  // the processor's model name ("unknown" where the system hides it)
};
MachineIdentity this_machine();

// Whether `calibration` was measured on `machine` (same host and processor).
bool measured_on(const v1::CostCalibration& calibration, const MachineIdentity& machine);

// `model` with its CPU cost coefficients replaced by the calibration's; error terms unchanged.
v1::CostAndErrorModel calibrated(const v1::CostAndErrorModel& model,
                                 const v1::CostCalibration& calibration);

// One line for a quote: "host (cpu), measured 2026-12-17 06:10 UTC, refined by 3 jobs".
std::string describe(const v1::CostCalibration& calibration);

// Which coefficient a job's CPU time speaks about: the last effect in the cost product.
struct CostEffects {
  bool capillary = false;
  bool viscous_bridge = false;
  bool rolling_resistance = false;
};

// Refines the coefficient of the job's effects by its measured / predicted CPU ratio (predicted
// with this calibration), in log space with weight max(1 / (jobs + 2), 1/10): the benchmark counts
// as one observation, and one unusual job moves a settled coefficient by a tenth of its ratio.
// Ratios that are not finite and positive are ignored.
void fold_in_job(v1::CostCalibration& calibration, const CostEffects& effects,
                 double measured_cpu_s, double predicted_cpu_s);

// Protobuf JSON (unknown fields refused; `origin` names the source in errors).
v1::CostCalibration calibration_from_json(const std::string& json, const std::string& origin);
std::string calibration_to_json(const v1::CostCalibration& calibration);

}  // namespace meniscus::accuracy
