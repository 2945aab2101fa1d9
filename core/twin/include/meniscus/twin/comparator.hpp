#pragma once
// The comparator: an experiment steady state against the simulations of the same material at the
// same (I, P*). A simulation near the experiment's I is used as measured; otherwise simulations
// that bracket it in I at that P* are interpolated (law_interpolation.hpp).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/twin/steady_point.hpp"
#include "meniscus/v1/twin.pb.h"

namespace meniscus::twin {

// When a simulation describes the experiment. Relative tolerances compare |a - b| / |b|.
struct MatchTolerances {
  double friction_abs = 0.01;
  double diameter_rel = 0.05;
  double density_rel = 0.05;
  double liquid_content_rel = 0.10;
  double surface_tension_rel = 0.10;
  double reduced_pressure_rel = 0.10;
  // A simulation this close in I (|I_sim / I_exp - 1|) is taken as measured at the point.
  double inertial_number_rel = 0.20;
  // Bracketing simulations may lie at most this factor below and above the experiment's I.
  double max_bracket_ratio = 10.0;
};

// |z| at or below this for both mu_eff and phi: experiment and simulation agree.
inline constexpr double kAgreementSigma = 2.0;

bool same_material(const MaterialKey& experiment, const MaterialKey& simulation,
                   const MatchTolerances& tolerances);
// Liquid contents (V_liquid / V_solid) within tolerance; 0 (dry) matches only 0.
bool same_liquid_content(double experiment, double simulation, const MatchTolerances& tolerances);
// Same dryness, and P* within tolerance when wet.
bool same_reduced_pressure(const std::optional<double>& experiment,
                           const std::optional<double>& simulation,
                           const MatchTolerances& tolerances);

enum class SimulationSource { kMeasured, kInterpolated };
std::string_view simulation_source_name(SimulationSource source);  // "measured", "interpolated"

// The four parts of a difference's uncertainty; the largest is named in the comparison.
enum class UncertaintyPart {
  kExperimentStatistical,
  kExperimentSystematic,
  kSimulationStatistical,
  kSimulationBias
};
// "experiment statistical", "experiment systematic", "simulation statistical", "simulation bias"
std::string_view uncertainty_part_name(UncertaintyPart part);

struct Comparison {
  SteadyPoint experiment;
  SimulationSource simulation_source = SimulationSource::kMeasured;
  std::string method;                  // "nearest", "fitted laws" or "log-linear"
  std::vector<std::uint64_t> job_ids;  // measured: the one simulation; interpolated: all used
  std::optional<std::int64_t> simulation_steady_state_id;  // measured only
  double simulation_inertial_number = 0;  // the measured simulation's, or the experiment's
  std::optional<double> simulation_reduced_pressure;
  Estimate simulation_mu_eff;
  Estimate simulation_solid_fraction;
  double simulation_mu_eff_bias = 0;  // the accuracy model's (interpolated: the largest used)
  double simulation_solid_fraction_bias = 0;
  // Simulation minus experiment; the error combines both statistical and both systematic parts
  // in quadrature.
  Estimate delta_mu_eff;
  Estimate delta_solid_fraction;
  double z_mu_eff = 0;  // delta / combined error (NaN when both errors are zero)
  double z_solid_fraction = 0;
  UncertaintyPart dominant_mu_eff = UncertaintyPart::kExperimentStatistical;
  UncertaintyPart dominant_solid_fraction = UncertaintyPart::kExperimentStatistical;
  bool agrees = false;
};

// The simulations that can describe the experiment: same material, same P*.
std::vector<SteadyPoint> candidate_simulations(const SteadyPoint& experiment,
                                               std::span<const SteadyPoint> simulations,
                                               const MatchTolerances& tolerances);

// nullopt when no simulation covers the experiment's state (then one may be simulated).
std::optional<Comparison> compare(const SteadyPoint& experiment,
                                  std::span<const SteadyPoint> simulations,
                                  const MatchTolerances& tolerances = {});

// Differences, combined uncertainty, z-scores and agreement of an experiment and a simulated
// value (the arithmetic of compare, for recomputation from stored steady states).
void fill_differences(Comparison& comparison);

// The message form (events, replies, `meniscus compare --json`). run_id = experiment.owner_id.
v1::Comparison to_message(const Comparison& comparison);

}  // namespace meniscus::twin
