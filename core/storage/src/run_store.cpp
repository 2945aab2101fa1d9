#include "meniscus/storage/run_store.hpp"

#include <sqlite3.h>

#include <fmt/compile.h>
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "meniscus/storage/job_store.hpp"
#include "message_row.hpp"
#include "stored_json.hpp"

namespace meniscus::storage {
namespace {

// Only the fields that are set: sample_json and cell_json are handed back as they were stored.
std::string message_to_json(const google::protobuf::Message& message) {
  return proto::to_json(message, {.unset_fields_shown = false});
}

std::optional<double> finite_or_null(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

// Tab-separated file values; NaN (text cells, empty cells) as an empty field.
std::string join_original(const v1::RunSample& sample) {
  std::string out;
  for (int i = 0; i < sample.original_size(); ++i) {
    if (i > 0) out += '\t';
    if (std::isfinite(sample.original(i))) {
      fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}"), sample.original(i));
    }
  }
  return out;
}

v1::RunState state_from_text(const std::string& status) {
  if (status == "finished") return v1::RUN_STATE_FINISHED;
  if (status == "aborted") return v1::RUN_STATE_ABORTED;
  return v1::RUN_STATE_ACQUIRING;
}

std::string state_text(v1::RunState state) {
  switch (state) {
    case v1::RUN_STATE_FINISHED:
      return "finished";
    case v1::RUN_STATE_ABORTED:
      return "aborted";
    default:
      return "acquiring";
  }
}

constexpr std::string_view kRunColumns =
    "r.run_id, r.name, r.status, r.source_file, r.source_sha256, r.source_format, r.operator_name, "
    "r.client, r.stored_samples, r.acked_seq, r.started_unix_ms, r.finished_unix_ms, "
    "r.source_encoding, r.status_message, r.sample_json, r.cell_json, "
    "(SELECT COUNT(*) FROM steady_states s WHERE s.run_id = r.run_id)";

v1::ExperimentRun read_run(Statement& row) {
  v1::ExperimentRun run;
  run.set_id(static_cast<std::uint64_t>(row.column_int(0)));
  run.set_name(row.column_text(1));
  run.set_state(state_from_text(row.column_text(2)));
  run.set_file(row.column_text(3));
  run.set_file_sha256(row.column_text(4));
  run.set_format(row.column_text(5));
  run.set_operator_name(row.column_text(6));
  run.set_client(row.column_text(7));
  run.set_points(static_cast<std::uint64_t>(row.column_int(8)));
  run.set_highest_seq(static_cast<std::uint64_t>(row.column_int(9)));
  run.set_started_unix_ms(row.column_int(10));
  run.set_finished_unix_ms(row.column_is_null(11) ? 0 : row.column_int(11));
  run.set_encoding(row.column_text(12));
  run.set_message(row.column_text(13));
  if (const auto json = row.column_text(14); !json.empty()) {
    *run.mutable_sample() = stored_message<v1::Sample>(json, "stored sample");
  }
  if (const auto json = row.column_text(15); !json.empty()) {
    *run.mutable_cell() = stored_message<v1::Cell>(json, "stored cell");
  }
  run.set_steady_states(static_cast<std::uint32_t>(row.column_int(16)));
  return run;
}

// The first seq in 1..acked_seq whose sample belongs to `block` or a later one (acked_seq + 1 when
// none does). Blocks never go back in seq order (the file is in order) and 1..acked_seq are all
// stored, so a binary search on the (run_id, seq) index finds it: there is no index on blocks.
std::int64_t first_seq_from_block(Database& db, std::uint64_t run_id, std::int64_t acked_seq,
                                  std::uint32_t block) {
  Statement at = db.prepare("SELECT block_index FROM raw_samples WHERE run_id = ? AND seq = ?");
  std::int64_t low = 1, high = acked_seq + 1;
  while (low < high) {
    const std::int64_t mid = low + (high - low) / 2;
    at.reset();
    at.bind_all(run_id, mid);
    if (at.step() && at.column_int(0) >= static_cast<std::int64_t>(block)) {
      high = mid;
    } else {
      low = mid + 1;
    }
  }
  return low;
}

}  // namespace

OpenedRun RunStore::open_run(const NewRun& run) {
  {
    Statement existing = db_.prepare("SELECT run_id FROM experiment_runs WHERE request_id = ?");
    existing.bind_all(run.request_id);
    if (existing.step()) return {static_cast<std::uint64_t>(existing.column_int(0)), true};
  }
  const v1::OpenRun& open = run.open;
  Transaction transaction(db_);
  // The cell goes to shear_cells once per geometry (named by its file, or by its radii).
  const std::string cell_name =
      open.cell().name().empty()
          ? fmt::format("annular R_i={} m R_o={} m", open.cell().inner_radius_m(),
                        open.cell().outer_radius_m())
          : open.cell().name();
  db_.prepare(
         "INSERT INTO shear_cells (name, inner_radius_m, outer_radius_m, cell_json) "
         "VALUES (?, ?, ?, ?) ON CONFLICT (name) DO NOTHING")
      .bind_all(cell_name, open.cell().inner_radius_m(), open.cell().outer_radius_m(),
                message_to_json(open.cell()))
      .run();
  Statement cell = db_.prepare("SELECT cell_id FROM shear_cells WHERE name = ?");
  cell.bind_all(cell_name);
  cell.step();
  const std::int64_t cell_id = cell.column_int(0);
  db_.prepare(
         "INSERT INTO experiment_runs (name, status, cell_id, liquid_content, grain_mass_kg, "
         "sample_json, source_file, source_format, source_sha256, started_unix_ms, request_id, "
         "client, operator_name, source_encoding, cell_json) "
         "VALUES (?, 'acquiring', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind_all(open.name(), cell_id, open.sample().liquid_content(), open.sample().grain_mass_kg(),
                message_to_json(open.sample()), open.file(), open.format(), open.file_sha256(),
                now_unix_ms(), run.request_id, run.client, open.operator_name(), open.encoding(),
                message_to_json(open.cell()))
      .run();
  const auto run_id = static_cast<std::uint64_t>(db_.last_insert_rowid());
  transaction.commit();
  return {run_id, false};
}

AppendOutcome RunStore::append(std::uint64_t run_id, const std::vector<v1::RunBlock>& blocks,
                               const std::vector<IngestedSample>& samples) {
  AppendOutcome outcome;
  Transaction transaction(db_);
  Statement insert_block = db_.prepare(
      "INSERT INTO run_blocks (run_id, block_index, name, source_line, block_json) "
      "VALUES (?, ?, ?, ?, ?) ON CONFLICT (run_id, block_index) DO NOTHING");
  for (const auto& block : blocks) {
    insert_block.bind_all(run_id, block.index(), block.name(), block.source_line(),
                          message_to_json(block));
    insert_block.run();
    insert_block.reset();
  }
  Statement insert_raw = db_.prepare(
      "INSERT INTO raw_samples (run_id, seq, time_s, torque_nm, normal_force_n, gap_m, "
      "rotation_rad_s, deflection_angle_rad, temperature_c, instrument_status, source_line, "
      "received_unix_ms, block_index, marked_invalid, original_values) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (run_id, seq) DO NOTHING");
  Statement insert_derived = db_.prepare(
      "INSERT INTO derived_samples (run_id, seq, time_s, shear_stress_pa, normal_stress_pa, "
      "shear_rate_per_s, strain, solid_fraction, mu_eff, inertial_number, reduced_pressure, "
      "block_index) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
      "ON CONFLICT (run_id, seq) DO NOTHING");
  const std::int64_t received = now_unix_ms();
  for (const auto& sample : samples) {
    const v1::RunSample& raw = sample.raw;
    const std::optional<double> temperature_c =
        raw.has_temperature_k() ? std::optional<double>(raw.temperature_k() - 273.15)
                                : std::nullopt;
    insert_raw.bind_all(run_id, raw.seq(), raw.time_s(), finite_or_null(raw.torque_nm()),
                        finite_or_null(raw.normal_force_n()), finite_or_null(raw.gap_m()),
                        finite_or_null(raw.rotation_rad_s()),
                        finite_or_null(raw.deflection_angle_rad()), temperature_c, raw.status(),
                        raw.source_line(), received, raw.block(), raw.marked_invalid() ? 1 : 0,
                        join_original(raw));
    insert_raw.run();
    insert_raw.reset();
    if (db_.changes() == 0) {
      ++outcome.duplicates;
      continue;
    }
    ++outcome.stored;
    if (!sample.derived) continue;
    const v1::RunSeriesPoint& d = *sample.derived;
    const std::optional<double> reduced_pressure =
        d.has_reduced_pressure() ? std::optional<double>(d.reduced_pressure()) : std::nullopt;
    insert_derived.bind_all(run_id, raw.seq(), d.time_s(), d.shear_stress_pa(),
                            d.normal_stress_pa(), d.shear_rate_per_s(), d.strain(),
                            d.solid_fraction(), d.mu_eff(), d.inertial_number(), reduced_pressure,
                            raw.block());
    insert_derived.run();
    insert_derived.reset();
  }
  // Acknowledge only what is stored without a gap: the client forgets 1..acked_seq.
  Statement acked = db_.prepare("SELECT acked_seq FROM experiment_runs WHERE run_id = ?");
  acked.bind_all(run_id);
  if (!acked.step()) throw StorageError(SQLITE_NOTFOUND, "no run " + std::to_string(run_id));
  std::int64_t contiguous = acked.column_int(0);
  // The batch's own samples are stored now (new or not): they extend the prefix without being
  // read back. Samples stored earlier beyond a gap (a batch that overtook a lost one) are found
  // by the scan, which is over at once otherwise.
  std::vector<std::int64_t> seqs;
  seqs.reserve(samples.size());
  for (const auto& sample : samples) seqs.push_back(static_cast<std::int64_t>(sample.raw.seq()));
  std::sort(seqs.begin(), seqs.end());
  for (const std::int64_t seq : seqs) {
    if (seq == contiguous + 1) ++contiguous;
  }
  Statement next = db_.prepare(
      "SELECT seq FROM raw_samples WHERE run_id = ? AND seq > ? ORDER BY seq LIMIT 100000");
  for (bool advanced = true; advanced;) {
    advanced = false;
    next.reset();
    next.bind_all(run_id, contiguous);
    while (next.step()) {
      if (next.column_int(0) != contiguous + 1) break;
      ++contiguous;
      advanced = true;
    }
  }
  std::optional<std::int64_t> contiguous_block;
  if (contiguous > 0) {
    Statement block =
        db_.prepare("SELECT block_index FROM raw_samples WHERE run_id = ? AND seq = ?");
    block.bind_all(run_id, contiguous);
    if (block.step()) contiguous_block = block.column_int(0);
  }
  outcome.acked_block = static_cast<std::uint32_t>(contiguous_block.value_or(0));
  db_.prepare(
         "UPDATE experiment_runs SET acked_seq = ?, stored_samples = stored_samples + ? "
         "WHERE run_id = ?")
      .bind_all(contiguous, outcome.stored, run_id)
      .run();
  transaction.commit();
  outcome.acked_seq = static_cast<std::uint64_t>(contiguous);
  return outcome;
}

void RunStore::finish_run(std::uint64_t run_id, v1::RunState state, const std::string& message,
                          const std::string& file_sha256) {
  Transaction transaction(db_);
  if (state == v1::RUN_STATE_ABORTED) {
    // An aborted run keeps its record and why, not half of its samples.
    for (const char* table : {"DELETE FROM raw_samples WHERE run_id = ?",
                              "DELETE FROM derived_samples WHERE run_id = ?",
                              "DELETE FROM steady_states WHERE run_id = ?",
                              "DELETE FROM run_blocks WHERE run_id = ?"}) {
      db_.prepare(table).bind_all(run_id).run();
    }
    db_.prepare("UPDATE experiment_runs SET stored_samples = 0, acked_seq = 0 WHERE run_id = ?")
        .bind_all(run_id)
        .run();
  }
  db_.prepare(
         "UPDATE experiment_runs SET status = ?, status_message = ?, finished_unix_ms = ?, "
         "source_sha256 = CASE WHEN ? = '' THEN source_sha256 ELSE ? END WHERE run_id = ?")
      .bind_all(state_text(state), message, now_unix_ms(), file_sha256, file_sha256, run_id)
      .run();
  transaction.commit();
}

std::optional<v1::ExperimentRun> RunStore::find_run(std::uint64_t run_id) {
  Statement row =
      db_.prepare(fmt::format("SELECT {} FROM experiment_runs r WHERE r.run_id = ?", kRunColumns));
  row.bind_all(run_id);
  if (!row.step()) return std::nullopt;
  return read_run(row);
}

std::vector<v1::ExperimentRun> RunStore::list_runs(std::uint32_t limit) {
  Statement row = db_.prepare(
      fmt::format("SELECT {} FROM experiment_runs r ORDER BY r.run_id DESC LIMIT ?", kRunColumns));
  row.bind_all(limit);
  std::vector<v1::ExperimentRun> runs;
  while (row.step()) runs.push_back(read_run(row));
  return runs;
}

std::string RunStore::sample_json(std::uint64_t run_id) {
  Statement row = db_.prepare("SELECT sample_json FROM experiment_runs WHERE run_id = ?");
  row.bind_all(run_id);
  return row.step() ? row.column_text(0) : std::string();
}

std::string RunStore::cell_json(std::uint64_t run_id) {
  Statement row = db_.prepare("SELECT cell_json FROM experiment_runs WHERE run_id = ?");
  row.bind_all(run_id);
  return row.step() ? row.column_text(0) : std::string();
}

std::vector<std::uint32_t> RunStore::unanalysed_blocks(std::uint64_t run_id,
                                                       std::optional<std::uint32_t> below_block) {
  Statement row = db_.prepare(
      "SELECT block_index FROM run_blocks WHERE run_id = ? AND analysed = 0 AND block_index < ? "
      "ORDER BY block_index");
  row.bind_all(run_id, below_block ? static_cast<std::int64_t>(*below_block)
                                   : std::numeric_limits<std::int64_t>::max());
  std::vector<std::uint32_t> blocks;
  while (row.step()) blocks.push_back(static_cast<std::uint32_t>(row.column_int(0)));
  return blocks;
}

RunStore::SeqRange RunStore::block_seq_range(std::uint64_t run_id, std::uint32_t block) {
  Statement acked = db_.prepare("SELECT acked_seq FROM experiment_runs WHERE run_id = ?");
  acked.bind_all(run_id);
  const std::int64_t acked_seq = acked.step() ? acked.column_int(0) : 0;
  return {first_seq_from_block(db_, run_id, acked_seq, block),
          first_seq_from_block(db_, run_id, acked_seq, block + 1) - 1};
}

BlockSeries RunStore::block_series(std::uint64_t run_id, std::uint32_t block) {
  BlockSeries series;
  series.block = block;
  Statement name = db_.prepare("SELECT name FROM run_blocks WHERE run_id = ? AND block_index = ?");
  name.bind_all(run_id, block);
  if (name.step()) series.name = name.column_text(0);
  // Only the block's own seq range is read: scanning the whole run for each block made the
  // analysis quadratic in the run's length.
  const SeqRange range = block_seq_range(run_id, block);
  const std::int64_t from = range.first;
  const std::int64_t to = range.last;
  // Two range scans of the (run_id, seq) indexes merged here by seq: a JOIN seeks raw_samples
  // once per row and costs three times as much.
  Statement raw = db_.prepare(
      "SELECT seq, gap_m, torque_nm, marked_invalid FROM raw_samples "
      "WHERE run_id = ? AND seq BETWEEN ? AND ? AND block_index = ? ORDER BY seq");
  raw.bind_all(run_id, from, to, block);
  Statement derived = db_.prepare(
      "SELECT seq, time_s, strain, mu_eff, solid_fraction, inertial_number, "
      "COALESCE(reduced_pressure, 0), shear_rate_per_s, normal_stress_pa, shear_stress_pa "
      "FROM derived_samples WHERE run_id = ? AND seq BETWEEN ? AND ? AND block_index = ? "
      "ORDER BY seq");
  derived.bind_all(run_id, from, to, block);
  bool raw_row = raw.step();
  while (derived.step()) {
    const std::int64_t seq = derived.column_int(0);
    while (raw_row && raw.column_int(0) < seq) raw_row = raw.step();
    if (!raw_row || raw.column_int(0) != seq) continue;
    if (raw.column_int(3) != 0) continue;  // flagged by the instrument
    series.time_s.push_back(derived.column_double(1));
    series.strain.push_back(derived.column_double(2));
    series.mu_eff.push_back(derived.column_double(3));
    series.solid_fraction.push_back(derived.column_double(4));
    series.inertial_number.push_back(derived.column_double(5));
    series.reduced_pressure.push_back(derived.column_double(6));
    series.shear_rate_per_s.push_back(derived.column_double(7));
    series.normal_stress_pa.push_back(derived.column_double(8));
    series.shear_stress_pa.push_back(derived.column_double(9));
    series.gap_m.push_back(raw.column_double(1));
    series.torque_nm.push_back(raw.column_double(2));
  }
  return series;
}

std::int64_t RunStore::store_block_steady_state(const v1::BlockSteadyState& block) {
  Transaction transaction(db_);
  db_.prepare("DELETE FROM steady_states WHERE run_id = ? AND block_index = ?")
      .bind_all(block.run_id(), block.block())
      .run();
  std::int64_t id = 0;
  if (block.has_steady()) {
    const v1::SteadyState& s = block.steady();
    const std::optional<double> pstar =
        s.dry() ? std::nullopt : std::optional<double>(s.reduced_pressure());
    const std::optional<double> pstar_err =
        s.dry() ? std::nullopt : std::optional<double>(s.reduced_pressure_err());
    db_.prepare(
           "INSERT INTO steady_states (source, run_id, from_strain, to_strain, from_time_s, "
           "to_time_s, samples, mu_eff, mu_eff_err, mu_eff_std, solid_fraction, "
           "solid_fraction_err, solid_fraction_std, inertial_number, inertial_number_err, "
           "reduced_pressure, normal_stress_pa, normal_stress_std_pa, shear_rate_per_s, "
           "torque_std_nm, gap_std_m, detected_unix_ms, block_index, block_name, shear_stress_pa, "
           "shear_stress_std_pa, gap_m, reduced_pressure_err, steady_json) "
           "VALUES ('experiment', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
           "?, ?, ?, ?, ?, ?, ?)")
        .bind_all(block.run_id(), s.strain_window().from_strain(), s.strain_window().to_strain(),
                  s.from_time_s(), s.to_time_s(), s.samples(), s.mu_eff(), s.mu_eff_err(),
                  s.mu_eff_std(), s.solid_fraction(), s.solid_fraction_err(),
                  s.solid_fraction_std(), s.inertial_number(), s.inertial_number_err(), pstar,
                  s.normal_stress_pa(), s.normal_stress_std_pa(), s.shear_rate_per_s(),
                  s.torque_std_nm(), s.gap_std_m(), now_unix_ms(), block.block(),
                  block.block_name(), s.shear_stress_pa(), s.shear_stress_std_pa(), s.gap_m(),
                  pstar_err, message_to_json(s))
        .run();
    id = db_.last_insert_rowid();
  }
  db_.prepare(
         "UPDATE run_blocks SET analysed = 1, steady_note = ? WHERE run_id = ? AND block_index = ?")
      .bind_all(block.note(), block.run_id(), block.block())
      .run();
  transaction.commit();
  return id;
}

std::vector<v1::BlockSteadyState> RunStore::block_steady_states(std::uint64_t run_id) {
  Statement row = db_.prepare(
      "SELECT b.block_index, b.name, b.steady_note, s.steady_state_id, s.steady_json "
      "FROM run_blocks b LEFT JOIN steady_states s "
      "ON s.run_id = b.run_id AND s.block_index = b.block_index "
      "WHERE b.run_id = ? ORDER BY b.block_index");
  row.bind_all(run_id);
  std::vector<v1::BlockSteadyState> out;
  while (row.step()) {
    v1::BlockSteadyState block;
    block.set_run_id(run_id);
    block.set_block(static_cast<std::uint32_t>(row.column_int(0)));
    block.set_block_name(row.column_text(1));
    block.set_note(row.column_text(2));
    if (!row.column_is_null(3)) {
      block.set_steady_state_id(static_cast<std::uint64_t>(row.column_int(3)));
      *block.mutable_steady() =
          stored_message<v1::SteadyState>(row.column_text(4), "stored steady state");
    }
    out.push_back(std::move(block));
  }
  return out;
}

std::vector<v1::RunSeriesPoint> RunStore::series(std::uint64_t run_id, std::uint32_t max_points,
                                                 std::uint64_t& total_points) {
  Statement count = db_.prepare("SELECT COUNT(*) FROM derived_samples WHERE run_id = ?");
  count.bind_all(run_id);
  count.step();
  total_points = static_cast<std::uint64_t>(count.column_int(0));
  // Every k-th point keeps the shape and the ends of the series.
  const std::uint64_t stride = max_points == 0 || total_points <= max_points
                                   ? 1
                                   : (total_points + max_points - 1) / max_points;
  // The columns of RunSeriesPoint's fields, in its order (read_fields).
  Statement row = db_.prepare(
      "SELECT d.seq, d.block_index, d.time_s, d.shear_stress_pa, d.normal_stress_pa, "
      "d.shear_rate_per_s, d.strain, d.solid_fraction, d.mu_eff, d.inertial_number, "
      "d.reduced_pressure, r.torque_nm, r.normal_force_n, r.gap_m FROM derived_samples d "
      "JOIN raw_samples r ON r.run_id = d.run_id AND r.seq = d.seq "
      "WHERE d.run_id = ? ORDER BY d.seq");
  row.bind_all(run_id);
  std::vector<v1::RunSeriesPoint> points;
  for (std::uint64_t i = 0; row.step(); ++i) {
    if (i % stride != 0 && i + 1 != total_points) continue;
    read_fields(row, 0, points.emplace_back());
  }
  return points;
}

}  // namespace meniscus::storage
