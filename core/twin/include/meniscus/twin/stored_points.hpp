#pragma once
// From stored rows to the twin's points: a steady state with its material's JSON (the run's
// sample file or the job's scene), and a stored comparison. Target meniscus::twin_store.
#include <optional>
#include <span>
#include <vector>

#include "meniscus/storage/database.hpp"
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

// The systematic parts the rows do not hold, read from what they point to: an experiment's
// calibration budget from its run's cell and sample files and the block's stored steady state
// (core/experiment/systematic_budget.hpp); a simulation's predicted bias from its job's summary
// under `model` (predicted_bias). Points whose files or summary cannot be read keep zero, and
// `problem` (when given) says why.
void add_experiment_systematic(storage::Database& db, SteadyPoint& experiment,
                               std::string* problem = nullptr);
void add_simulation_bias(storage::Database& db, const v1::CostAndErrorModel& model,
                         SteadyPoint& simulation);
// The budget of a steady state of `run_id` not yet stored, into its *_systematic fields.
void add_experiment_systematic(storage::Database& db, std::uint64_t run_id, v1::SteadyState& steady,
                               std::string* problem = nullptr);

// Enough of a stored comparison for the report and for recomputation (values and errors).
Comparison comparison_from_message(const v1::Comparison& message);

}  // namespace meniscus::twin
