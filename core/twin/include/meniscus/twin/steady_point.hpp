#pragma once
// A steady state as the twin sees it: which material was sheared, at which state (I, P*), and
// what came out (mu_eff, phi with their standard errors). Experiments and simulations alike.
#include <cstdint>
#include <optional>
#include <string>

#include "meniscus/rheology/fits.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/result.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::twin {

using rheology::Estimate;

// What makes two samples the same material for the comparator (config tolerances in matching).
struct MaterialKey {
  double friction = 0;
  double diameter_m = 0;
  double density_kg_m3 = 0;
  double liquid_content = 0;       // V_liquid / V_solid; 0 when dry
  double surface_tension_n_m = 0;  // 0 when dry
  bool wet() const { return liquid_content > 0 && surface_tension_n_m > 0; }
};

enum class Source { kExperiment, kSimulation };

struct SteadyPoint {
  Source source = Source::kSimulation;
  std::uint64_t owner_id = 0;                   // run id (experiment) or job id (simulation)
  std::optional<std::int64_t> steady_state_id;  // row in storage, when stored
  std::string block;  // the experiment's step label (e.g. "3"); empty for simulations
  MaterialKey material;
  std::string material_name;  // the sample's or the scene's name, for selection by name
  double inertial_number = 0;
  std::optional<double> reduced_pressure;  // nullopt when dry
  Estimate mu_eff;                         // the standard error is the statistical part
  Estimate solid_fraction;
  // One standard deviation of what the statistics do not see: an experiment's calibration budget
  // (core/experiment/systematic_budget.hpp), a simulation's predicted bias (predicted_bias).
  double mu_eff_systematic = 0;
  double solid_fraction_systematic = 0;
};

// The material a scene simulates (grains, friction, capillary block).
MaterialKey material_of(const v1::Scene& scene);

// The steady state of a finished simulation. Throws InputError when the summary is not "ok".
SteadyPoint simulation_point(const v1::Scene& scene, const v1::Summary& summary,
                             std::uint64_t job_id);

// The accuracy model's bias terms (accuracy.proto ErrorTerms) for the configuration that ran, in
// quadrature: finite_size / N, timestep f^2, stiffness / kappa. The statistics term is left out:
// the run measured its own standard error.
double predicted_bias(const v1::ErrorTerms& terms, double particles, double timestep_fraction,
                      double kappa);
// The bias of mu_eff and phi of the run behind `summary`, into point's *_systematic.
void add_predicted_bias(const v1::CostAndErrorModel& model, const v1::Summary& summary,
                        SteadyPoint& point);

}  // namespace meniscus::twin
