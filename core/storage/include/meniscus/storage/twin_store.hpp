#pragma once
// Typed access to what the twin reads and writes: steady states (of experiments and of
// simulations) with the material they belong to, and comparisons. Same conventions as JobStore:
// writes on the writer thread, reads on a connection of their own.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/result.pb.h"
#include "meniscus/v1/twin.pb.h"

namespace meniscus::storage {

struct StoredSteadyState {
  std::int64_t steady_state_id = 0;
  std::string source;        // "experiment" or "simulation"
  std::uint64_t run_id = 0;  // experiment
  std::uint64_t job_id = 0;  // simulation
  double mu_eff = 0;
  double mu_eff_err = 0;
  double solid_fraction = 0;
  double solid_fraction_err = 0;
  double inertial_number = 0;
  std::optional<double> reduced_pressure;  // NULL when dry
  double normal_stress_pa = 0;
  double shear_rate_per_s = 0;
  double from_strain = 0;
  double to_strain = 0;
  std::string block_name;  // experiment: the block (step) of the log
  // What the material is: the run's sample file (experiment_runs.sample_json) or the job's scene
  // (jobs.scene_json), both protobuf JSON.
  std::string material_json;
};

struct SteadyStateFilter {
  std::string source;  // "experiment", "simulation" or empty for both
  std::optional<double> min_inertial_number, max_inertial_number;
  std::optional<double> min_reduced_pressure, max_reduced_pressure;  // a bound drops dry ones
  std::uint64_t run_id = 0;                                          // 0 = any
  std::uint32_t limit = 10000;
};

class TwinStore {
 public:
  explicit TwinStore(Database& db) : db_(db) {}

  // The steady state of a finished simulation, from its summary; one per job (a second call
  // returns the first row's id).
  std::int64_t insert_simulation_steady_state(std::uint64_t job_id, const v1::Summary& summary);
  std::vector<StoredSteadyState> steady_states(const SteadyStateFilter& filter);
  std::optional<StoredSteadyState> steady_state(std::int64_t steady_state_id);

  // Stores the comparison (run_id, experiment_steady_state_id set) and returns its id.
  std::uint64_t insert_comparison(const v1::Comparison& comparison);
  // Oldest first; run_id 0 = every run.
  std::vector<v1::Comparison> comparisons(std::uint64_t run_id = 0, std::uint32_t limit = 10000);

 private:
  Database& db_;
};

}  // namespace meniscus::storage
