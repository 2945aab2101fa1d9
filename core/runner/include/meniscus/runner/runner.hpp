#pragma once
// Runs one scene from start to summary: preparation, sheared run, sampling, steady state.
// Shared by `meniscus run` (local) and the daemon's workers, so both give the same result.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/morphology.pb.h"
#include "meniscus/v1/result.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::runner {

// One row of timeseries.csv (SI units; averages over the sample interval where it makes sense).
struct SeriesRow {
  double strain = 0;
  double time_s = 0;
  double mu_eff = 0;
  double solid_fraction = 0;
  double coordination = 0;
  double normal_stress_pa = 0;  // measured sigma_yy
  double shear_stress_pa = 0;   // measured sigma_xy (sign: positive)
  double cell_height_m = 0;     // L_y
  double kinetic_energy_j = 0;  // of the velocity fluctuations
  double max_overlap_over_d = 0;
};

struct Progress {
  std::string phase;  // "preparation" or "shear"
  std::uint64_t step = 0;
  double strain = 0;         // shear strain done (0 during preparation)
  double target_strain = 0;  // strain the run will stop at
  double steps_per_s = 0;
  double eta_s = 0;  // estimated wall time left, seconds
  double mu_eff = 0;
  double solid_fraction = 0;
  double normal_stress_pa = 0;  // sigma_yy
};

// What a caller asks a running simulation to do; polled at least every ~0.1 s of wall time.
enum class Control { kContinue, kSuspend, kCancel };

struct RunOptions {
  int threads = 1;
  double progress_interval_s = 0.5;
  std::function<void(const Progress&)> on_progress;
  std::function<void(const SeriesRow&)> on_sample;
  // Checkpoints: the callback receives the complete state as bytes, every checkpoint_interval_s
  // of wall time (0 = never) and when a suspend is requested.
  double checkpoint_interval_s = 0;
  std::function<void(const std::string& checkpoint)> on_checkpoint;
  std::function<Control()> poll_control;
  // Resume from bytes an earlier on_checkpoint received; the trajectory is then the same as that
  // of a run that was never stopped.
  std::optional<std::string> resume_from;
  // Stop (and checkpoint) after this many steps of the sheared run: for tests of resumption.
  std::optional<std::uint64_t> stop_after_steps;
  // Refuse, before any step, a scene whose sheared run or preparation needs more steps than this
  // (InputError naming max_steps). Absent: only counts beyond what a step counter holds.
  std::optional<std::uint64_t> max_steps;
  // Book the energy balance of the sheared run (a slower instantiation of the engine).
  bool energy_audit = false;
  // The cost and error model that resolves accuracy-targeted scenes (absent: the shipped one).
  std::optional<meniscus::v1::CostAndErrorModel> accuracy_model;
};

// The liquid's morphology at one sample (output.morphology only): its classes and fractions as
// summary.json's morphology has them, for that sample alone.
struct MorphologyRow {
  double strain = 0;
  meniscus::v1::SimulatedMorphology morphology;
};

struct RunResult {
  meniscus::v1::Summary summary;  // status "ok", "cancelled", "suspended" or an error text
  std::vector<SeriesRow> series;
  std::vector<MorphologyRow> morphology_series;  // empty unless the scene asks for it
};

// An accuracy-targeted scene is first resolved into N, strain, f and kappa by the model; a run
// whose standard errors miss the target when its strain is done extends its strain (up to the
// model's max_strain_extension) before it reports; the summary says whether it met the target.
// Throws meniscus::InputError for an invalid scene (the field is named) and
// meniscus::NumericalError when the numerics fail (what diverged, at which step).
RunResult run_scene(const meniscus::v1::Scene& scene, const RunOptions& options);

}  // namespace meniscus::runner
