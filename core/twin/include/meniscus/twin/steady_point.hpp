#pragma once
// A steady state as the twin sees it: which material was sheared, at which state (I, P*), and
// what came out (mu_eff, phi with their standard errors). Experiments and simulations alike.
#include <cstdint>
#include <optional>
#include <string>

#include "meniscus/rheology/fits.hpp"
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
  Estimate mu_eff;
  Estimate solid_fraction;
};

// The material a scene simulates (grains, friction, capillary block).
MaterialKey material_of(const v1::Scene& scene);

// The steady state of a finished simulation. Throws InputError when the summary is not "ok".
SteadyPoint simulation_point(const v1::Scene& scene, const v1::Summary& summary,
                             std::uint64_t job_id);

}  // namespace meniscus::twin
