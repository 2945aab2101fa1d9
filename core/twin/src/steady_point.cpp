#include "meniscus/twin/steady_point.hpp"

#include <cmath>

#include "meniscus/common/error.hpp"

namespace meniscus::twin {

MaterialKey material_of(const v1::Scene& scene) {
  MaterialKey key;
  key.friction = scene.material().friction();
  key.diameter_m = scene.grains().diameter_m();
  key.density_kg_m3 = scene.grains().density_kg_m3();
  if (scene.effects().has_capillary()) {
    key.liquid_content = scene.effects().capillary().liquid_content();
    key.surface_tension_n_m = scene.effects().capillary().surface_tension_n_m();
  }
  return key;
}

SteadyPoint simulation_point(const v1::Scene& scene, const v1::Summary& summary,
                             std::uint64_t job_id) {
  if (summary.status() != "ok") {
    throw InputError("status", "simulation " + std::to_string(job_id) +
                                   " has no steady state (status '" + summary.status() + "')");
  }
  SteadyPoint point;
  point.source = Source::kSimulation;
  point.owner_id = job_id;
  point.material = material_of(scene);
  point.inertial_number = summary.inertial_number();
  if (summary.has_reduced_pressure()) point.reduced_pressure = summary.reduced_pressure();
  point.mu_eff = {summary.mu_eff(), summary.mu_eff_err()};
  point.solid_fraction = {summary.solid_fraction(), summary.solid_fraction_err()};
  return point;
}

double predicted_bias(const v1::ErrorTerms& terms, double particles, double timestep_fraction,
                      double kappa) {
  const double size = particles > 0 ? terms.finite_size() / particles : 0;
  const double step = terms.timestep() * timestep_fraction * timestep_fraction;
  const double soft = kappa > 0 ? terms.stiffness() / kappa : 0;
  return std::sqrt(size * size + step * step + soft * soft);
}

void add_predicted_bias(const v1::CostAndErrorModel& model, const v1::Summary& summary,
                        SteadyPoint& point) {
  const double n = summary.particles();
  point.mu_eff_systematic =
      predicted_bias(model.mu_eff(), n, summary.timestep_fraction(), summary.kappa());
  point.solid_fraction_systematic =
      predicted_bias(model.solid_fraction(), n, summary.timestep_fraction(), summary.kappa());
}

}  // namespace meniscus::twin
