#include "meniscus/accuracy/calibration.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>

#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::accuracy {
namespace {

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string processor_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    const auto start = line.find_first_not_of(' ', colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

std::string utc_text(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &tm);
  return text;
}

}  // namespace

MachineIdentity this_machine() {
  return {host_name(), processor_model()};
}

bool measured_on(const v1::CostCalibration& calibration, const MachineIdentity& machine) {
  return calibration.machine() == machine.machine && calibration.cpu_model() == machine.cpu_model;
}

v1::CostAndErrorModel calibrated(const v1::CostAndErrorModel& model,
                                 const v1::CostCalibration& calibration) {
  v1::CostAndErrorModel out = model;
  out.set_cpu_s_per_particle_step(calibration.cpu_s_per_particle_step());
  out.set_capillary_cost_factor(calibration.capillary_cost_factor());
  out.set_viscous_bridge_cost_factor(calibration.viscous_bridge_cost_factor());
  out.set_rolling_resistance_cost_factor(calibration.rolling_resistance_cost_factor());
  out.set_source(model.source() + "; CPU costs calibrated on " + describe(calibration));
  return out;
}

std::string describe(const v1::CostCalibration& calibration) {
  std::string text = calibration.machine() + " (" + calibration.cpu_model() + "), measured " +
                     utc_text(calibration.measured_unix_s());
  if (calibration.jobs_folded_in() > 0)
    text += ", refined by " + std::to_string(calibration.jobs_folded_in()) + " jobs";
  return text;
}

void fold_in_job(v1::CostCalibration& calibration, const CostEffects& effects,
                 double measured_cpu_s, double predicted_cpu_s) {
  const double ratio = measured_cpu_s / predicted_cpu_s;
  if (!(std::isfinite(ratio) && ratio > 0)) return;
  const double weight = std::max(1.0 / (calibration.jobs_folded_in() + 2.0), 0.1);
  const double scale = std::exp(weight * std::log(ratio));
  if (effects.rolling_resistance) {
    calibration.set_rolling_resistance_cost_factor(calibration.rolling_resistance_cost_factor() *
                                                   scale);
  } else if (effects.viscous_bridge) {
    calibration.set_viscous_bridge_cost_factor(calibration.viscous_bridge_cost_factor() * scale);
  } else if (effects.capillary) {
    calibration.set_capillary_cost_factor(calibration.capillary_cost_factor() * scale);
  } else {
    calibration.set_cpu_s_per_particle_step(calibration.cpu_s_per_particle_step() * scale);
  }
  calibration.set_jobs_folded_in(calibration.jobs_folded_in() + 1);
}

v1::CostCalibration calibration_from_json(const std::string& json, const std::string& origin) {
  v1::CostCalibration calibration;
  const auto status = proto::from_json(json, calibration, proto::UnknownFields::kRejected);
  if (!status.ok()) throw InputError(origin, std::string(status.message()));
  for (const double c :
       {calibration.cpu_s_per_particle_step(), calibration.capillary_cost_factor(),
        calibration.viscous_bridge_cost_factor(), calibration.rolling_resistance_cost_factor()}) {
    if (!(std::isfinite(c) && c > 0))
      throw InputError(origin, "every cost coefficient must be positive and finite");
  }
  return calibration;
}

std::string calibration_to_json(const v1::CostCalibration& calibration) {
  return proto::to_json(calibration, {.indented = true});
}

}  // namespace meniscus::accuracy
