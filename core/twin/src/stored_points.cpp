#include "meniscus/twin/stored_points.hpp"

#include "meniscus/common/error.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/experiment/systematic_budget.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/run_store.hpp"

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

void add_experiment_systematic(storage::Database& db, std::uint64_t run_id, v1::SteadyState& steady,
                               std::string* problem) {
  storage::RunStore runs(db);
  try {
    experiment::add_systematic_uncertainty(
        experiment::parse_cell_json(runs.cell_json(run_id), "run " + std::to_string(run_id)),
        parse_sample_json(runs.sample_json(run_id)), steady);
  } catch (const std::exception& e) {
    if (problem) *problem = e.what();
  }
}

void add_experiment_systematic(storage::Database& db, SteadyPoint& experiment,
                               std::string* problem) {
  for (auto& block : storage::RunStore(db).block_steady_states(experiment.owner_id)) {
    if (!block.has_steady() ||
        static_cast<std::int64_t>(block.steady_state_id()) != experiment.steady_state_id)
      continue;
    add_experiment_systematic(db, experiment.owner_id, *block.mutable_steady(), problem);
    experiment.mu_eff_systematic = block.steady().mu_eff_systematic();
    experiment.solid_fraction_systematic = block.steady().solid_fraction_systematic();
    return;
  }
  if (problem) *problem = "its block's steady state is not stored";
}

void add_simulation_bias(storage::Database& db, const v1::CostAndErrorModel& model,
                         SteadyPoint& simulation) {
  if (const auto summary = storage::JobStore(db).result_summary(simulation.owner_id))
    add_predicted_bias(model, *summary, simulation);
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
  c.experiment.mu_eff_systematic = m.experiment().mu_eff_systematic();
  c.experiment.solid_fraction_systematic = m.experiment().solid_fraction_systematic();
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
  c.simulation_mu_eff_bias = m.simulation().mu_eff_systematic();
  c.simulation_solid_fraction_bias = m.simulation().solid_fraction_systematic();
  fill_differences(c);
  return c;
}

}  // namespace meniscus::twin
