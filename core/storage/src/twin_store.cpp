#include "meniscus/storage/twin_store.hpp"

#include <sqlite3.h>

#include "meniscus/storage/job_store.hpp"
#include "stored_json.hpp"

namespace meniscus::storage {
namespace {

constexpr std::string_view kSteadyColumns =
    "SELECT s.steady_state_id, s.source, s.run_id, s.job_id, s.mu_eff, s.mu_eff_err, "
    "s.solid_fraction, "
    "s.solid_fraction_err, s.inertial_number, s.reduced_pressure, s.normal_stress_pa, "
    "s.shear_rate_per_s, s.from_strain, s.to_strain, COALESCE(r.sample_json, j.scene_json, ''), "
    "s.block_name "
    "FROM steady_states s LEFT JOIN experiment_runs r ON r.run_id = s.run_id "
    "LEFT JOIN jobs j ON j.job_id = s.job_id ";

double column_or_zero(const Statement& row, int column) {
  return row.column_is_null(column) ? 0.0 : row.column_double(column);
}

StoredSteadyState read_steady(const Statement& row) {
  StoredSteadyState s;
  s.steady_state_id = row.column_int(0);
  s.source = row.column_text(1);
  s.run_id = row.column_is_null(2) ? 0 : static_cast<std::uint64_t>(row.column_int(2));
  s.job_id = row.column_is_null(3) ? 0 : static_cast<std::uint64_t>(row.column_int(3));
  s.mu_eff = column_or_zero(row, 4);
  s.mu_eff_err = column_or_zero(row, 5);
  s.solid_fraction = column_or_zero(row, 6);
  s.solid_fraction_err = column_or_zero(row, 7);
  s.inertial_number = column_or_zero(row, 8);
  s.reduced_pressure = row.column_optional_double(9);
  s.normal_stress_pa = column_or_zero(row, 10);
  s.shear_rate_per_s = column_or_zero(row, 11);
  s.from_strain = column_or_zero(row, 12);
  s.to_strain = column_or_zero(row, 13);
  s.material_json = row.column_text(14);
  s.block_name = row.column_text(15);
  return s;
}

}  // namespace

std::int64_t TwinStore::insert_simulation_steady_state(std::uint64_t job_id,
                                                       const v1::Summary& summary) {
  Statement existing = db_.prepare(
      "SELECT steady_state_id FROM steady_states WHERE source = 'simulation' AND job_id = ?");
  existing.bind_all(job_id);
  if (existing.step()) return existing.column_int(0);
  db_.prepare(
         "INSERT INTO steady_states (source, job_id, from_strain, to_strain, samples, mu_eff, "
         "mu_eff_err, mu_eff_std, solid_fraction, solid_fraction_err, solid_fraction_std, "
         "inertial_number, reduced_pressure, normal_stress_pa, shear_rate_per_s, "
         "detected_unix_ms) VALUES ('simulation', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind_all(
          job_id, summary.steady_from_strain(), summary.strain(),
          static_cast<std::int64_t>(summary.steady_samples()), summary.mu_eff(),
          summary.mu_eff_err(), summary.mu_eff_std(), summary.solid_fraction(),
          summary.solid_fraction_err(), summary.solid_fraction_std(), summary.inertial_number(),
          summary.has_reduced_pressure() ? std::optional(summary.reduced_pressure()) : std::nullopt,
          summary.normal_stress_pa(), summary.shear_rate_per_s(), now_unix_ms())
      .run();
  return db_.last_insert_rowid();
}

std::vector<StoredSteadyState> TwinStore::steady_states(const SteadyStateFilter& filter) {
  // NULL parameters switch a condition off; values are always bound.
  std::string sql(kSteadyColumns);
  sql +=
      "WHERE (?1 IS NULL OR s.source = ?1) AND (?2 IS NULL OR s.inertial_number >= ?2) "
      "AND (?3 IS NULL OR s.inertial_number <= ?3) AND (?4 IS NULL OR s.reduced_pressure >= ?4) "
      "AND (?5 IS NULL OR s.reduced_pressure <= ?5) AND (?6 = 0 OR s.run_id = ?6) "
      "ORDER BY s.steady_state_id LIMIT ?7";
  Statement statement = db_.prepare(sql);
  statement.bind(1, filter.source.empty() ? std::optional<std::string>()
                                          : std::optional<std::string>(filter.source));
  statement.bind(2, filter.min_inertial_number);
  statement.bind(3, filter.max_inertial_number);
  statement.bind(4, filter.min_reduced_pressure);
  statement.bind(5, filter.max_reduced_pressure);
  statement.bind(6, filter.run_id);
  statement.bind(7, filter.limit);
  std::vector<StoredSteadyState> rows;
  while (statement.step()) rows.push_back(read_steady(statement));
  return rows;
}

std::optional<StoredSteadyState> TwinStore::steady_state(std::int64_t steady_state_id) {
  std::string sql(kSteadyColumns);
  sql += "WHERE s.steady_state_id = ?";
  Statement statement = db_.prepare(sql);
  statement.bind(1, steady_state_id);
  if (!statement.step()) return std::nullopt;
  return read_steady(statement);
}

std::uint64_t TwinStore::insert_comparison(const v1::Comparison& c) {
  const auto optional_id = [](std::uint64_t id) {
    return id == 0 ? std::optional<std::int64_t>() : std::optional(static_cast<std::int64_t>(id));
  };
  const std::int64_t compared = c.compared_unix_ms() != 0 ? c.compared_unix_ms() : now_unix_ms();
  Transaction transaction(db_);
  db_.prepare(
         "INSERT INTO comparisons (run_id, experiment_steady_state_id, job_id, "
         "simulation_steady_state_id, mu_eff_difference, mu_eff_difference_err, "
         "solid_fraction_difference, solid_fraction_difference_err, agrees, notes, "
         "compared_unix_ms, block, inertial_number, reduced_pressure, simulation_source, "
         "simulation_mu_eff, simulation_mu_eff_err, simulation_solid_fraction, "
         "simulation_solid_fraction_err, z_mu_eff, z_solid_fraction, comparison_json) "
         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, '')")
      .bind_all(c.run_id(), c.experiment_steady_state_id(), optional_id(c.job_id()),
                optional_id(static_cast<std::uint64_t>(c.simulation_steady_state_id())),
                c.delta_mu_eff(), c.delta_mu_eff_err(), c.delta_solid_fraction(),
                c.delta_solid_fraction_err(), c.agrees() ? 1 : 0, c.method(), compared, c.block(),
                c.inertial_number(),
                c.has_reduced_pressure() ? std::optional(c.reduced_pressure()) : std::nullopt,
                c.simulation_source(), c.simulation().mu_eff(), c.simulation().mu_eff_err(),
                c.simulation().solid_fraction(), c.simulation().solid_fraction_err(), c.z_mu_eff(),
                c.z_solid_fraction())
      .run();
  const auto id = static_cast<std::uint64_t>(db_.last_insert_rowid());
  v1::Comparison stored = c;
  stored.set_comparison_id(id);
  stored.set_compared_unix_ms(compared);
  db_.prepare("UPDATE comparisons SET comparison_json = ? WHERE comparison_id = ?")
      .bind_all(proto::to_json(stored), id)
      .run();
  transaction.commit();
  return id;
}

std::vector<v1::Comparison> TwinStore::comparisons(std::uint64_t run_id, std::uint32_t limit) {
  Statement statement = db_.prepare(
      "SELECT comparison_json FROM comparisons WHERE (?1 = 0 OR run_id = ?1) "
      "ORDER BY comparison_id LIMIT ?2");
  statement.bind_all(run_id, limit);
  std::vector<v1::Comparison> rows;
  while (statement.step())
    rows.push_back(stored_message<v1::Comparison>(statement.column_text(0), "stored comparison"));
  return rows;
}

}  // namespace meniscus::storage
