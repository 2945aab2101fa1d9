#include "meniscus/twin/comparator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meniscus/twin/law_interpolation.hpp"

namespace meniscus::twin {
namespace {

bool within_relative(double a, double reference, double tolerance) {
  if (reference == 0) return a == 0;
  return std::abs(a - reference) <= tolerance * std::abs(reference);
}

double z_score(double delta, double error) {
  if (error > 0) return delta / error;
  return delta == 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
}

struct Difference {
  Estimate delta;
  UncertaintyPart dominant;
};

// The four parts in quadrature; ties go to the earlier part of UncertaintyPart.
Difference difference(const Estimate& simulation, double simulation_bias,
                      const Estimate& experiment, double experiment_systematic) {
  const double parts[] = {experiment.standard_error, experiment_systematic,
                          simulation.standard_error, simulation_bias};
  std::size_t largest = 0;
  double sum_of_squares = 0;
  for (std::size_t i = 0; i < std::size(parts); ++i) {
    sum_of_squares += parts[i] * parts[i];
    if (parts[i] > parts[largest]) largest = i;
  }
  return {{simulation.value - experiment.value, std::sqrt(sum_of_squares)},
          static_cast<UncertaintyPart>(largest)};
}

v1::SteadyValues steady_values(double inertial_number, const std::optional<double>& p_star,
                               const Estimate& mu_eff, double mu_eff_systematic,
                               const Estimate& solid_fraction, double solid_fraction_systematic) {
  v1::SteadyValues values;
  values.set_mu_eff(mu_eff.value);
  values.set_mu_eff_err(mu_eff.standard_error);
  values.set_mu_eff_systematic(mu_eff_systematic);
  values.set_solid_fraction(solid_fraction.value);
  values.set_solid_fraction_err(solid_fraction.standard_error);
  values.set_solid_fraction_systematic(solid_fraction_systematic);
  values.set_inertial_number(inertial_number);
  if (p_star) values.set_reduced_pressure(*p_star);
  return values;
}

}  // namespace

bool same_material(const MaterialKey& experiment, const MaterialKey& simulation,
                   const MatchTolerances& tolerances) {
  if (experiment.wet() != simulation.wet()) return false;
  const bool grains =
      std::abs(simulation.friction - experiment.friction) <= tolerances.friction_abs &&
      within_relative(simulation.diameter_m, experiment.diameter_m, tolerances.diameter_rel) &&
      within_relative(simulation.density_kg_m3, experiment.density_kg_m3, tolerances.density_rel);
  if (!grains || !experiment.wet()) return grains;
  return same_liquid_content(experiment.liquid_content, simulation.liquid_content, tolerances) &&
         within_relative(simulation.surface_tension_n_m, experiment.surface_tension_n_m,
                         tolerances.surface_tension_rel);
}

bool same_liquid_content(double experiment, double simulation, const MatchTolerances& tolerances) {
  return within_relative(simulation, experiment, tolerances.liquid_content_rel);
}

bool same_reduced_pressure(const std::optional<double>& experiment,
                           const std::optional<double>& simulation,
                           const MatchTolerances& tolerances) {
  if (experiment.has_value() != simulation.has_value()) return false;
  return !experiment || within_relative(*simulation, *experiment, tolerances.reduced_pressure_rel);
}

std::string_view uncertainty_part_name(UncertaintyPart part) {
  // In the enum's order.
  constexpr std::string_view kNames[] = {"experiment statistical", "experiment systematic",
                                         "simulation statistical", "simulation bias"};
  return kNames[static_cast<std::size_t>(part)];
}

std::string_view simulation_source_name(SimulationSource source) {
  return source == SimulationSource::kMeasured ? "measured" : "interpolated";
}

std::vector<SteadyPoint> candidate_simulations(const SteadyPoint& experiment,
                                               std::span<const SteadyPoint> simulations,
                                               const MatchTolerances& tolerances) {
  std::vector<SteadyPoint> candidates;
  for (const auto& s : simulations) {
    if (same_material(experiment.material, s.material, tolerances) &&
        same_reduced_pressure(experiment.reduced_pressure, s.reduced_pressure, tolerances) &&
        std::isfinite(s.mu_eff.value) && std::isfinite(s.solid_fraction.value))
      candidates.push_back(s);
  }
  return candidates;
}

void fill_differences(Comparison& c) {
  const auto mu = difference(c.simulation_mu_eff, c.simulation_mu_eff_bias, c.experiment.mu_eff,
                             c.experiment.mu_eff_systematic);
  const auto phi = difference(c.simulation_solid_fraction, c.simulation_solid_fraction_bias,
                              c.experiment.solid_fraction, c.experiment.solid_fraction_systematic);
  c.delta_mu_eff = mu.delta;
  c.dominant_mu_eff = mu.dominant;
  c.delta_solid_fraction = phi.delta;
  c.dominant_solid_fraction = phi.dominant;
  c.z_mu_eff = z_score(c.delta_mu_eff.value, c.delta_mu_eff.standard_error);
  c.z_solid_fraction = z_score(c.delta_solid_fraction.value, c.delta_solid_fraction.standard_error);
  c.agrees =
      std::abs(c.z_mu_eff) <= kAgreementSigma && std::abs(c.z_solid_fraction) <= kAgreementSigma;
}

std::optional<Comparison> compare(const SteadyPoint& experiment,
                                  std::span<const SteadyPoint> simulations,
                                  const MatchTolerances& tolerances) {
  const double i = experiment.inertial_number;
  if (!(i > 0)) return std::nullopt;
  const auto candidates = candidate_simulations(experiment, simulations, tolerances);

  Comparison comparison;
  comparison.experiment = experiment;

  // Nearest in log I; measured when within tolerance. Ties go to the smaller error.
  const SteadyPoint* nearest = nullptr;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (const auto& s : candidates) {
    if (!(s.inertial_number > 0)) continue;
    const double distance = std::abs(std::log(s.inertial_number / i));
    if (distance < nearest_distance || (distance == nearest_distance &&
                                        s.mu_eff.standard_error < nearest->mu_eff.standard_error)) {
      nearest = &s;
      nearest_distance = distance;
    }
  }
  if (nearest != nullptr &&
      std::abs(nearest->inertial_number / i - 1) <= tolerances.inertial_number_rel) {
    comparison.simulation_source = SimulationSource::kMeasured;
    comparison.method = "nearest";
    comparison.job_ids = {nearest->owner_id};
    comparison.simulation_steady_state_id = nearest->steady_state_id;
    comparison.simulation_inertial_number = nearest->inertial_number;
    comparison.simulation_reduced_pressure = nearest->reduced_pressure;
    comparison.simulation_mu_eff = nearest->mu_eff;
    comparison.simulation_solid_fraction = nearest->solid_fraction;
    comparison.simulation_mu_eff_bias = nearest->mu_eff_systematic;
    comparison.simulation_solid_fraction_bias = nearest->solid_fraction_systematic;
    fill_differences(comparison);
    return comparison;
  }

  const auto interpolated =
      interpolate_in_inertial_number(candidates, i, tolerances.max_bracket_ratio);
  if (!interpolated) return std::nullopt;
  comparison.simulation_source = SimulationSource::kInterpolated;
  comparison.method = interpolated->method;
  // The interpolation carries the bias of the runs it used: the largest, not their mean, since a
  // bias does not average out.
  for (const auto& s : candidates) {
    comparison.job_ids.push_back(s.owner_id);
    comparison.simulation_mu_eff_bias =
        std::max(comparison.simulation_mu_eff_bias, s.mu_eff_systematic);
    comparison.simulation_solid_fraction_bias =
        std::max(comparison.simulation_solid_fraction_bias, s.solid_fraction_systematic);
  }
  comparison.simulation_inertial_number = i;
  comparison.simulation_reduced_pressure = experiment.reduced_pressure;
  comparison.simulation_mu_eff = interpolated->mu_eff;
  comparison.simulation_solid_fraction = interpolated->solid_fraction;
  fill_differences(comparison);
  return comparison;
}

v1::Comparison to_message(const Comparison& c) {
  v1::Comparison message;
  message.set_run_id(c.experiment.owner_id);
  message.set_block(c.experiment.block);
  message.set_inertial_number(c.experiment.inertial_number);
  if (c.experiment.reduced_pressure) message.set_reduced_pressure(*c.experiment.reduced_pressure);
  *message.mutable_experiment() =
      steady_values(c.experiment.inertial_number, c.experiment.reduced_pressure,
                    c.experiment.mu_eff, c.experiment.mu_eff_systematic,
                    c.experiment.solid_fraction, c.experiment.solid_fraction_systematic);
  *message.mutable_simulation() = steady_values(
      c.simulation_inertial_number, c.simulation_reduced_pressure, c.simulation_mu_eff,
      c.simulation_mu_eff_bias, c.simulation_solid_fraction, c.simulation_solid_fraction_bias);
  message.set_delta_mu_eff(c.delta_mu_eff.value);
  message.set_delta_mu_eff_err(c.delta_mu_eff.standard_error);
  message.set_delta_solid_fraction(c.delta_solid_fraction.value);
  message.set_delta_solid_fraction_err(c.delta_solid_fraction.standard_error);
  message.set_z_mu_eff(c.z_mu_eff);
  message.set_z_solid_fraction(c.z_solid_fraction);
  message.set_dominant_uncertainty_mu_eff(std::string(uncertainty_part_name(c.dominant_mu_eff)));
  message.set_dominant_uncertainty_solid_fraction(
      std::string(uncertainty_part_name(c.dominant_solid_fraction)));
  message.set_simulation_source(std::string(simulation_source_name(c.simulation_source)));
  if (c.simulation_source == SimulationSource::kMeasured && !c.job_ids.empty())
    message.set_job_id(c.job_ids.front());
  for (const auto id : c.job_ids) message.add_job_ids(id);
  message.set_agrees(c.agrees);
  message.set_method(c.method);
  if (c.experiment.steady_state_id)
    message.set_experiment_steady_state_id(*c.experiment.steady_state_id);
  if (c.simulation_steady_state_id)
    message.set_simulation_steady_state_id(*c.simulation_steady_state_id);
  return message;
}

}  // namespace meniscus::twin
