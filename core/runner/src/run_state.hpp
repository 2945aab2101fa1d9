#pragma once
// What a run carries besides the engine, and its checkpoint: the schedule, the series so far and
// the time spent, so that a resumed run finishes with the same series and summary.
#include <cstdint>
#include <string>
#include <vector>

#include "meniscus/runner/runner.hpp"
#include "morphology_sampler.hpp"

namespace meniscus::runner {

// Per-sample stress components that the summary needs but timeseries.csv does not show.
struct SampleExtras {
  double sigma_xx_pa = 0;
  double sigma_zz_pa = 0;
  double coordination_non_rattlers = 0;
  double bridges_per_grain = 0;
  double pairs_per_grain = 0;
};

struct RunState {
  bool shearing = false;  // false: still in the preparation
  std::uint64_t prep_steps = 0;
  std::uint64_t shear_steps = 0;  // steps done in the sheared run
  double prep_wall_s = 0;
  double shear_wall_s = 0;
  double cpu_s = 0;
  double preparation_solid_fraction = 0;
  double max_overlap_over_d = 0;  // over the sheared run
  double stored_energy_at_shear_start_j = 0;
  std::uint64_t target_shear_steps = 0;  // 0: the plan's; more once extended towards a target
  std::vector<SeriesRow> series;
  std::vector<SampleExtras> extras;
  std::vector<MorphologySample> morphology;  // one per sample with output.morphology, else none
};

// The checkpoint ends with a BLAKE2b checksum of its bytes; older checkpoints without one load.
std::string save_run_state(const std::string& scene_bytes, const RunState& state,
                           const std::string& engine_bytes);
// Throws meniscus::InputError (field "checkpoint") when the checkpoint is corrupt (its checksum
// does not match, or it does not parse) or belongs to another scene.
void load_run_state(const std::string& checkpoint, const std::string& scene_bytes, RunState& state,
                    std::string& engine_bytes);

}  // namespace meniscus::runner
