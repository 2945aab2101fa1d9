#include "meniscus/storage/job_store.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cmath>

#include "message_row.hpp"
#include "stored_json.hpp"

namespace meniscus::storage {
namespace {

// Columns read by read_job(), in this order.
constexpr std::string_view kJobColumns =
    "job_id, name, priority, status, client, status_message, particles, progress_fraction, "
    "strain_done, target_strain, submitted_unix_ms, started_unix_ms, finished_unix_ms, attempts, "
    "checkpoint_strain, accuracy_model_id, accuracy_model";

std::string select_jobs(std::string_view rest) {
  std::string sql = "SELECT ";
  sql += kJobColumns;
  sql += " FROM jobs ";
  sql += rest;
  return sql;
}

// Indices of at most max_points rows out of total, evenly spread, first and last included.
std::vector<std::size_t> thinned_indices(std::size_t total, std::size_t max_points) {
  std::vector<std::size_t> indices;
  if (max_points == 0 || total <= max_points) {
    for (std::size_t i = 0; i < total; ++i) indices.push_back(i);
    return indices;
  }
  if (max_points == 1) return {total - 1};
  for (std::size_t k = 0; k < max_points; ++k) {
    const double position = static_cast<double>(k) * static_cast<double>(total - 1) /
                            static_cast<double>(max_points - 1);
    indices.push_back(static_cast<std::size_t>(std::llround(position)));
  }
  return indices;
}

}  // namespace

std::string_view job_state_text(v1::JobState state) {
  switch (state) {
    case v1::JOB_STATE_QUEUED:
      return "queued";
    case v1::JOB_STATE_RUNNING:
      return "running";
    case v1::JOB_STATE_DONE:
      return "done";
    case v1::JOB_STATE_FAILED:
      return "failed";
    case v1::JOB_STATE_CANCELLED:
      return "cancelled";
    default:
      return "unspecified";
  }
}

std::optional<v1::JobState> job_state_from_text(std::string_view text) {
  for (const auto state : {v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_DONE,
                           v1::JOB_STATE_FAILED, v1::JOB_STATE_CANCELLED}) {
    if (job_state_text(state) == text) return state;
  }
  return std::nullopt;
}

bool is_final_state(v1::JobState state) {
  return state == v1::JOB_STATE_DONE || state == v1::JOB_STATE_FAILED ||
         state == v1::JOB_STATE_CANCELLED;
}

std::int64_t now_unix_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

InsertedJob JobStore::insert_job(const NewJob& job) {
  Transaction transaction(db_);
  const InsertedJob inserted = insert_job_in_transaction(job);
  transaction.commit();
  return inserted;
}

InsertedJob JobStore::insert_job_in_transaction(const NewJob& job) {
  Statement insert = db_.prepare(
      "INSERT INTO jobs (request_id, client, name, priority, status, scene_json, particles, "
      "target_strain, submitted_unix_ms, accuracy_model_id, accuracy_model, scene_key, "
      "cost_calibration_json) "
      "VALUES (?, ?, ?, ?, 'queued', ?, ?, ?, ?, ?, ?, NULLIF(?, ''), ?) "
      "ON CONFLICT (request_id) DO NOTHING");
  insert
      .bind_all(job.request_id, job.client, job.name, job.priority, job.scene_json, job.particles,
                job.target_strain, now_unix_ms(), job.accuracy_model_id, job.accuracy_model,
                job.scene_key, job.cost_calibration_json)
      .run();
  if (db_.changes() == 0) {
    const auto existing = job_for_request(job.request_id);
    if (!existing) throw StorageError(SQLITE_INTERNAL, "insert_job: conflict without a row");
    return {*existing, true};
  }
  const auto job_id = static_cast<std::uint64_t>(db_.last_insert_rowid());
  Statement tag = db_.prepare("INSERT OR IGNORE INTO job_tags (job_id, tag) VALUES (?, ?)");
  for (const auto& name : job.tags) {
    tag.reset();
    tag.bind_all(job_id, name).run();
  }
  return {job_id, false};
}

std::optional<std::uint64_t> JobStore::reusable_job(std::string_view scene_key) {
  Statement statement = db_.prepare(
      "SELECT job_id FROM jobs WHERE scene_key = ? AND status IN ('done', 'queued', 'running') "
      "ORDER BY status = 'done' DESC, job_id DESC LIMIT 1");
  statement.bind(1, scene_key);
  if (!statement.step()) return std::nullopt;
  return static_cast<std::uint64_t>(statement.column_int(0));
}

std::vector<std::string> JobStore::tags_of(std::uint64_t job_id) {
  Statement statement = db_.prepare("SELECT tag FROM job_tags WHERE job_id = ? ORDER BY tag");
  statement.bind(1, job_id);
  std::vector<std::string> tags;
  while (statement.step()) tags.push_back(statement.column_text(0));
  return tags;
}

v1::Job JobStore::read_job(const Statement& row) {
  v1::Job job;
  job.set_id(static_cast<std::uint64_t>(row.column_int(0)));
  job.set_name(row.column_text(1));
  job.set_priority(static_cast<std::int32_t>(row.column_int(2)));
  job.set_state(job_state_from_text(row.column_text(3)).value_or(v1::JOB_STATE_UNSPECIFIED));
  job.set_client(row.column_text(4));
  job.set_message(row.column_text(5));
  job.set_particles(static_cast<std::uint32_t>(row.column_int(6)));
  job.set_progress_fraction(row.column_double(7));
  job.set_strain(row.column_double(8));
  job.set_target_strain(row.column_double(9));
  job.set_submitted_unix_ms(row.column_int(10));
  job.set_started_unix_ms(row.column_int(11));   // NULL reads as 0
  job.set_finished_unix_ms(row.column_int(12));  // NULL reads as 0
  job.set_attempts(static_cast<std::uint32_t>(row.column_int(13)));
  job.set_checkpoint_strain(row.column_double(14));
  job.set_accuracy_model_id(static_cast<std::uint64_t>(row.column_int(15)));  // NULL reads as 0
  job.set_accuracy_model(row.column_text(16));
  for (auto& tag : tags_of(job.id())) job.add_tags(std::move(tag));
  return job;
}

std::optional<v1::Job> JobStore::find_job(std::uint64_t job_id) {
  Statement statement = db_.prepare(select_jobs("WHERE job_id = ?"));
  statement.bind(1, job_id);
  if (!statement.step()) return std::nullopt;
  return read_job(statement);
}

std::optional<std::uint64_t> JobStore::job_for_request(std::string_view request_id) {
  Statement statement = db_.prepare("SELECT job_id FROM jobs WHERE request_id = ?");
  statement.bind(1, request_id);
  if (!statement.step()) return std::nullopt;
  return static_cast<std::uint64_t>(statement.column_int(0));
}

std::vector<v1::Job> JobStore::list_jobs(const JobFilter& filter) {
  // One fixed statement; an empty or zero parameter switches its condition off.
  Statement statement = db_.prepare(
      select_jobs("WHERE (?1 = '' OR instr(?1, ',' || status || ',') > 0) "
                  "AND (?2 = '' OR client = ?2) "
                  "AND (?3 = 0 OR submitted_unix_ms >= ?3) "
                  "AND (?4 = 0 OR submitted_unix_ms < ?4) "
                  "AND (?5 = '' OR EXISTS (SELECT 1 FROM job_tags t "
                  "                        WHERE t.job_id = jobs.job_id AND t.tag = ?5)) "
                  "ORDER BY job_id DESC LIMIT ?6"));
  std::string states;
  for (const auto state : filter.states) {
    states += ",";
    states += job_state_text(state);
    states += ",";
  }
  statement.bind_all(states, filter.client, filter.submitted_after_unix_ms,
                     filter.submitted_before_unix_ms, filter.tag, filter.limit);
  std::vector<v1::Job> jobs;
  while (statement.step()) jobs.push_back(read_job(statement));
  return jobs;
}

std::uint32_t JobStore::count_jobs(std::string_view client, v1::JobState state) {
  Statement statement = db_.prepare("SELECT count(*) FROM jobs WHERE client = ? AND status = ?");
  statement.bind_all(client, job_state_text(state));
  statement.step();
  return static_cast<std::uint32_t>(statement.column_int(0));
}

std::optional<std::string> JobStore::scene_json(std::uint64_t job_id) {
  Statement statement = db_.prepare("SELECT scene_json FROM jobs WHERE job_id = ?");
  statement.bind(1, job_id);
  if (!statement.step()) return std::nullopt;
  return statement.column_text(0);
}

std::vector<UnfinishedJob> JobStore::unfinished_jobs() {
  Statement statement = db_.prepare(
      "SELECT job_id, status, priority FROM jobs WHERE status IN ('running', 'queued') "
      "ORDER BY status = 'running' DESC, priority DESC, job_id");
  std::vector<UnfinishedJob> jobs;
  while (statement.step()) {
    jobs.push_back({static_cast<std::uint64_t>(statement.column_int(0)),
                    job_state_from_text(statement.column_text(1)).value_or(v1::JOB_STATE_QUEUED),
                    static_cast<int>(statement.column_int(2))});
  }
  return jobs;
}

bool JobStore::mark_running(std::uint64_t job_id) {
  Statement statement = db_.prepare(
      "UPDATE jobs SET status = 'running', attempts = attempts + 1, "
      "started_unix_ms = coalesce(started_unix_ms, ?2) "
      "WHERE job_id = ?1 AND status IN ('queued', 'running')");
  statement.bind_all(job_id, now_unix_ms()).run();
  return db_.changes() == 1;
}

bool JobStore::set_priority(std::uint64_t job_id, int priority) {
  db_.prepare("UPDATE jobs SET priority = ?2 WHERE job_id = ?1 AND status = 'queued'")
      .bind_all(job_id, priority)
      .run();
  return db_.changes() == 1;
}

void JobStore::update_progress(std::uint64_t job_id, double progress_fraction, double strain_done) {
  db_.prepare(
         "UPDATE jobs SET progress_fraction = ?2, strain_done = ?3 "
         "WHERE job_id = ?1 AND status = 'running'")
      .bind_all(job_id, progress_fraction, strain_done)
      .run();
}

void JobStore::save_checkpoint(std::uint64_t job_id, std::string_view checkpoint, double strain) {
  db_.prepare(
         "UPDATE jobs SET checkpoint = ?2, checkpoint_strain = ?3, checkpoint_unix_ms = ?4 "
         "WHERE job_id = ?1 AND status = 'running'")
      .bind_all(job_id, Blob{checkpoint}, strain, now_unix_ms())
      .run();
}

std::optional<std::string> JobStore::checkpoint(std::uint64_t job_id) {
  Statement statement =
      db_.prepare("SELECT checkpoint FROM jobs WHERE job_id = ? AND checkpoint IS NOT NULL");
  statement.bind(1, job_id);
  if (!statement.step()) return std::nullopt;
  return statement.column_blob(0);
}

bool JobStore::finish_job(std::uint64_t job_id, v1::JobState state, std::string_view message) {
  db_.prepare(
         "UPDATE jobs SET status = ?2, status_message = ?3, finished_unix_ms = ?4, "
         "checkpoint = NULL WHERE job_id = ?1 AND status IN ('queued', 'running')")
      .bind_all(job_id, job_state_text(state), message, now_unix_ms())
      .run();
  return db_.changes() == 1;
}

void JobStore::store_result(std::uint64_t job_id, const v1::Summary& summary,
                            const std::vector<v1::SeriesPoint>& series) {
  Transaction transaction(db_);
  db_.prepare(
         "INSERT OR REPLACE INTO simulation_results (job_id, status, mu_eff, mu_eff_err, "
         "solid_fraction, solid_fraction_err, coordination, inertial_number, reduced_pressure, "
         "normal_stress_pa, shear_rate_per_s, particles, steps, strain, steady_from_strain, "
         "wall_s, seed, engine_version, summary_json, stored_unix_ms) "
         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind_all(
          job_id, summary.status(), summary.mu_eff(), summary.mu_eff_err(),
          summary.solid_fraction(), summary.solid_fraction_err(), summary.coordination(),
          summary.inertial_number(),
          summary.has_reduced_pressure() ? std::optional(summary.reduced_pressure()) : std::nullopt,
          summary.normal_stress_pa(), summary.shear_rate_per_s(), summary.particles(),
          summary.steps(), summary.strain(), summary.steady_from_strain(), summary.wall_s(),
          summary.seed(), summary.engine_version(), proto::to_json(summary), now_unix_ms())
      .run();
  // simulation_samples: job_id, then SeriesPoint's fields as columns of the same names.
  const google::protobuf::Descriptor& point_fields = *v1::SeriesPoint::descriptor();
  std::string placeholders = "?";
  for (int i = 0; i < point_fields.field_count(); ++i) placeholders += ", ?";
  Statement insert = db_.prepare("INSERT OR REPLACE INTO simulation_samples (job_id, " +
                                 field_names(point_fields) + ") VALUES (" + placeholders + ")");
  for (const auto& point : series) {
    insert.reset();
    insert.bind(1, job_id);
    bind_fields(insert, 2, point);
    insert.run();
  }
  db_.prepare(
         "UPDATE jobs SET status = 'done', status_message = '', progress_fraction = 1, "
         "strain_done = ?2, finished_unix_ms = ?3, checkpoint = NULL WHERE job_id = ?1")
      .bind_all(job_id, summary.strain(), now_unix_ms())
      .run();
  transaction.commit();
}

std::optional<v1::Summary> JobStore::result_summary(std::uint64_t job_id) {
  Statement statement = db_.prepare("SELECT summary_json FROM simulation_results WHERE job_id = ?");
  statement.bind(1, job_id);
  if (!statement.step()) return std::nullopt;
  return stored_message<v1::Summary>(statement.column_text(0), "stored summary");
}

SeriesPage JobStore::series(std::uint64_t job_id, std::uint32_t max_points) {
  Statement statement = db_.prepare("SELECT " + field_names(*v1::SeriesPoint::descriptor()) +
                                    " FROM simulation_samples WHERE job_id = ? ORDER BY seq");
  statement.bind(1, job_id);
  std::vector<v1::SeriesPoint> all;
  while (statement.step()) read_fields(statement, 0, all.emplace_back());
  SeriesPage page;
  page.total_points = static_cast<std::uint32_t>(all.size());
  for (const std::size_t index : thinned_indices(all.size(), max_points)) {
    page.points.push_back(all[index]);
  }
  return page;
}

}  // namespace meniscus::storage
