#pragma once
// From stored rows to the twin's points: a steady state with its material's JSON (the run's
// sample file or the job's scene), and a stored comparison. Target meniscus::twin_store.
#include <optional>
#include <span>
#include <vector>

#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/auto_scene.hpp"
#include "meniscus/twin/comparator.hpp"
#include "meniscus/v1/lab.pb.h"

namespace meniscus::twin {

// Throws InputError when the JSON is not a Sample.
v1::Sample parse_sample_json(std::string_view json);

// nullopt when the material JSON cannot be read (a row written by another tool).
std::optional<SteadyPoint> steady_point(const storage::StoredSteadyState& row);
std::vector<SteadyPoint> steady_points(std::span<const storage::StoredSteadyState> rows);

// Enough of a stored comparison for the report and for recomputation (values and errors).
Comparison comparison_from_message(const v1::Comparison& message);

}  // namespace meniscus::twin
