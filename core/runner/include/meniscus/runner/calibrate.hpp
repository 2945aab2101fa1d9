#pragma once
// The benchmark behind a machine's cost calibration (accuracy/calibration.hpp): four short runs
// of the quick material (dry, capillary, capillary + viscous bridge, rolling resistance) on one
// thread, each run's CPU time against the reference model's prediction for the same scene. The
// ratios scale the reference's coefficients, so a quote priced with the calibration reproduces
// the benchmark's CPU times, preparation included, as quotes of real jobs must.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::runner {

// Told after each benchmark run: its label and its CPU time.
using CalibrationProgress = std::function<void(const std::string& label, double cpu_s)>;

// The four benchmark scenes, in the order measured: dry, capillary, capillary + viscous, rolling.
struct CalibrationScene {
  std::string label;
  meniscus::v1::Scene scene;
};
std::vector<CalibrationScene> calibration_scenes();

// The calibration that makes the reference model, with its CPU coefficients scaled, predict each
// scene's measured CPU time (`measured_cpu_s` in the scenes' order).
meniscus::v1::CostCalibration calibration_from_measurements(
    const meniscus::v1::CostAndErrorModel& reference, const std::vector<CalibrationScene>& scenes,
    const std::vector<double>& measured_cpu_s);

// Thrown by measure_cost_calibration when `stop_requested` turned true (a daemon stopping).
class CalibrationStopped : public std::runtime_error {
 public:
  CalibrationStopped() : std::runtime_error("the calibration benchmark was stopped") {}
};

// Runs the benchmark here; `reference` supplies the error terms and the coefficients scaled.
// `stop_requested` is polled as the runs go (about every 0.1 s).
meniscus::v1::CostCalibration measure_cost_calibration(
    const meniscus::v1::CostAndErrorModel& reference, const CalibrationProgress& on_run = {},
    const std::function<bool()>& stop_requested = {});

}  // namespace meniscus::runner
