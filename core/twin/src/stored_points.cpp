#include "meniscus/twin/stored_points.hpp"

#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::twin {
namespace {

template <class Message>
std::optional<Message> parse_json(std::string_view json) {
  Message message;
  if (!proto::from_json(json, message, proto::UnknownFields::kIgnored).ok()) return std::nullopt;
  return message;
}

}  // namespace

v1::Sample parse_sample_json(std::string_view json) {
  v1::Sample sample;
  const auto status = proto::from_json(json, sample, proto::UnknownFields::kRejected);
  if (!status.ok()) throw InputError("sample", std::string(status.message()));
  return sample;
}

std::optional<SteadyPoint> steady_point(const storage::StoredSteadyState& row) {
  SteadyPoint p;
  p.steady_state_id = row.steady_state_id;
  p.inertial_number = row.inertial_number;
  p.reduced_pressure = row.reduced_pressure;
  p.mu_eff = {row.mu_eff, row.mu_eff_err};
  p.solid_fraction = {row.solid_fraction, row.solid_fraction_err};
  if (row.source == "experiment") {
    const auto sample = parse_json<v1::Sample>(row.material_json);
    if (!sample) return std::nullopt;
    p.source = Source::kExperiment;
    p.owner_id = row.run_id;
    p.material = material_of(sample_description(*sample));
    p.material_name = sample->name();
    p.block = row.block_name;
  } else {
    const auto scene = parse_json<v1::Scene>(row.material_json);
    if (!scene) return std::nullopt;
    p.source = Source::kSimulation;
    p.owner_id = row.job_id;
    p.material = material_of(*scene);
    p.material_name = scene->name();
  }
  if (!p.material.wet()) p.reduced_pressure.reset();
  return p;
}

std::vector<SteadyPoint> steady_points(std::span<const storage::StoredSteadyState> rows) {
  std::vector<SteadyPoint> points;
  for (const auto& row : rows)
    if (auto p = steady_point(row)) points.push_back(*std::move(p));
  return points;
}

Comparison comparison_from_message(const v1::Comparison& m) {
  Comparison c;
  c.experiment.source = Source::kExperiment;
  c.experiment.owner_id = m.run_id();
  c.experiment.block = m.block();
  c.experiment.inertial_number = m.inertial_number();
  if (m.has_reduced_pressure()) c.experiment.reduced_pressure = m.reduced_pressure();
  c.experiment.mu_eff = {m.experiment().mu_eff(), m.experiment().mu_eff_err()};
  c.experiment.solid_fraction = {m.experiment().solid_fraction(),
                                 m.experiment().solid_fraction_err()};
  if (m.experiment_steady_state_id() != 0)
    c.experiment.steady_state_id = m.experiment_steady_state_id();
  c.simulation_source = m.simulation_source() == "interpolated" ? SimulationSource::kInterpolated
                                                                : SimulationSource::kMeasured;
  c.method = m.method();
  c.job_ids.assign(m.job_ids().begin(), m.job_ids().end());
  if (m.simulation_steady_state_id() != 0)
    c.simulation_steady_state_id = m.simulation_steady_state_id();
  c.simulation_inertial_number = m.simulation().inertial_number();
  if (m.simulation().has_reduced_pressure())
    c.simulation_reduced_pressure = m.simulation().reduced_pressure();
  c.simulation_mu_eff = {m.simulation().mu_eff(), m.simulation().mu_eff_err()};
  c.simulation_solid_fraction = {m.simulation().solid_fraction(),
                                 m.simulation().solid_fraction_err()};
  fill_differences(c);
  return c;
}

}  // namespace meniscus::twin
