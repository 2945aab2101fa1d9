#include "meniscus/accuracy/calibration_cache.hpp"

#include <cstdlib>

#include "meniscus/common/atomic_file.hpp"

namespace meniscus::accuracy {
namespace {

namespace fs = std::filesystem;

bool set(const char* value) {
  return value != nullptr && *value != '\0';
}

}  // namespace

fs::path calibration_cache_path(const EnvironmentLookup& environment) {
  if (const char* path = environment("MENISCUS_CALIBRATION"); set(path)) return path;
  const fs::path file = fs::path("meniscus") / "calibration.json";
  if (const char* cache = environment("XDG_CACHE_HOME"); set(cache)) return cache / file;
  const char* home = environment("HOME");
  return fs::path(set(home) ? home : ".") / ".cache" / file;
}

fs::path calibration_cache_path() {
  return calibration_cache_path([](const char* name) { return std::getenv(name); });
}

CachedCalibration load_cached_calibration(const fs::path& path, const MachineIdentity& machine) {
  const auto bytes = read_whole_file(path);
  if (!bytes) return {std::nullopt, "no calibration cached at " + path.string()};
  v1::CostCalibration calibration = calibration_from_json(*bytes, path.string());
  if (!measured_on(calibration, machine)) {
    return {std::nullopt, "the calibration at " + path.string() + " was measured on " +
                              calibration.machine() + " (" + calibration.cpu_model() +
                              "), not on this machine: ignored"};
  }
  return {std::move(calibration), ""};
}

CachedCalibration load_this_machines_calibration() {
  return load_cached_calibration(calibration_cache_path(), this_machine());
}

void save_cached_calibration(const fs::path& path, const v1::CostCalibration& calibration) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  write_file_atomically(path, calibration_to_json(calibration));
}

PricingModel pricing_model(const v1::CostAndErrorModel& model, const CachedCalibration& cached) {
  if (!cached.calibration) return {model, kShippedCoefficients};
  return {calibrated(model, *cached.calibration), describe(*cached.calibration)};
}

}  // namespace meniscus::accuracy
