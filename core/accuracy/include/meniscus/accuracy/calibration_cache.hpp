#pragma once
// This machine's cost calibration (calibration.hpp) kept between runs, so that a local quote is
// priced for the machine without repeating the benchmark: $MENISCUS_CALIBRATION if set, else
// $XDG_CACHE_HOME/meniscus/calibration.json, else ~/.cache/meniscus/calibration.json. A cache
// measured on another machine (a shared home directory) is ignored, since its costs would
// misprice this one.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "meniscus/accuracy/calibration.hpp"

namespace meniscus::accuracy {

// Reads one environment variable (nullptr when unset); std::getenv outside tests.
using EnvironmentLookup = std::function<const char*(const char*)>;

std::filesystem::path calibration_cache_path(const EnvironmentLookup& environment);
std::filesystem::path calibration_cache_path();  // from the process's environment

struct CachedCalibration {
  std::optional<v1::CostCalibration> calibration;  // absent: none for this machine
  std::string note;  // why it is absent (no file, another machine); empty when present
};

// The calibration cached at `path` when it was measured on `machine`. A file that is there but
// not a calibration throws InputError naming the path.
CachedCalibration load_cached_calibration(const std::filesystem::path& path,
                                          const MachineIdentity& machine);

// The calibration cached for this machine at calibration_cache_path().
CachedCalibration load_this_machines_calibration();

// Writes the calibration atomically, creating the folder.
void save_cached_calibration(const std::filesystem::path& path,
                             const v1::CostCalibration& calibration);

// The model that prices jobs here and the line a quote shows for it (Quote.calibration): the
// model calibrated with the cached calibration, or unchanged with "shipped coefficients".
struct PricingModel {
  v1::CostAndErrorModel model;
  std::string calibration;
};
PricingModel pricing_model(const v1::CostAndErrorModel& model, const CachedCalibration& cached);

// Quote.calibration when no calibration of this machine priced the quote.
inline constexpr const char* kShippedCoefficients =
    "shipped coefficients (no calibration of this machine: run `meniscus calibrate`)";

}  // namespace meniscus::accuracy
