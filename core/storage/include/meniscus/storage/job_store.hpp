#pragma once
// Typed access to the simulation tables: jobs, job_tags, simulation_results, simulation_samples.
// A JobStore is a view over one connection; writes belong on the writer thread (writer.hpp),
// reads on any connection of their own.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/bus.pb.h"
#include "meniscus/v1/result.pb.h"

namespace meniscus::storage {

// The text stored in jobs.status: the public state names of design.md. Spelled out rather than
// derived from the proto's enum names so that a rename in the proto cannot change stored data.
std::string_view job_state_text(v1::JobState state);
std::optional<v1::JobState> job_state_from_text(std::string_view text);
bool is_final_state(v1::JobState state);  // done, failed, cancelled

std::int64_t now_unix_ms();

struct NewJob {
  std::string request_id;
  std::string client;
  std::string name;
  std::vector<std::string> tags;
  int priority = 0;
  std::string scene_json;
  std::uint32_t particles = 0;
  double target_strain = 0;
  // The stored cost and error model that resolved an accuracy target (nullopt: the shipped
  // default, or no target), and its label (Job.accuracy_model).
  std::optional<std::uint64_t> accuracy_model_id;
  std::string accuracy_model;
  // Reuse key of the scene as it will run (core/campaign's scene_key); empty: none kept.
  std::string scene_key;
  // The cost calibration that priced the target (v1::CostCalibration as protobuf JSON; empty:
  // the shipped coefficients). Read back with CalibrationStore::of_job.
  std::string cost_calibration_json;
};

struct InsertedJob {
  std::uint64_t job_id = 0;
  bool duplicate = false;  // the request_id had already created this job
};

struct JobFilter {
  std::vector<v1::JobState> states;           // any of them; all when empty
  std::string tag;                            // any when empty
  std::string client;                         // any when empty
  std::int64_t submitted_after_unix_ms = 0;   // inclusive; 0 = unbounded
  std::int64_t submitted_before_unix_ms = 0;  // exclusive; 0 = unbounded
  std::uint32_t limit = 1000;                 // newest first
};

// A job that has not finished, as needed to (re)start it.
struct UnfinishedJob {
  std::uint64_t job_id = 0;
  v1::JobState state = v1::JOB_STATE_QUEUED;  // running: it was interrupted
  int priority = 0;
};

struct SeriesPage {
  std::vector<v1::SeriesPoint> points;
  std::uint32_t total_points = 0;
};

class JobStore {
 public:
  explicit JobStore(Database& db) : db_(db) {}

  // Idempotent on request_id: a second insert with the same request_id changes nothing and
  // returns the first job.
  InsertedJob insert_job(const NewJob& job);
  // The same inside a transaction the caller holds (a campaign inserts its jobs and cells as one).
  InsertedJob insert_job_in_transaction(const NewJob& job);

  // The job whose result a scene with this reuse key can take: the newest done one, else the
  // newest queued or running one (its result will come); nullopt when every such job failed or
  // was cancelled, or none exists.
  std::optional<std::uint64_t> reusable_job(std::string_view scene_key);

  std::optional<v1::Job> find_job(std::uint64_t job_id);
  std::optional<std::uint64_t> job_for_request(std::string_view request_id);
  std::vector<v1::Job> list_jobs(const JobFilter& filter);
  std::uint32_t count_jobs(std::string_view client, v1::JobState state);
  std::optional<std::string> scene_json(std::uint64_t job_id);

  // Queued and interrupted (running) jobs, in the order they should run: interrupted first, then
  // by priority (higher first), then by submission.
  std::vector<UnfinishedJob> unfinished_jobs();

  // queued|running -> running, one more attempt. False when the job is no longer runnable (it was
  // cancelled meanwhile, or it does not exist).
  bool mark_running(std::uint64_t job_id);
  // A queued job's priority; false when it is not queued (running, final, or no such job).
  bool set_priority(std::uint64_t job_id, int priority);
  void update_progress(std::uint64_t job_id, double progress_fraction, double strain_done);
  void save_checkpoint(std::uint64_t job_id, std::string_view checkpoint, double strain);
  std::optional<std::string> checkpoint(std::uint64_t job_id);

  // Moves an unfinished job to a final state (failed or cancelled) and drops its checkpoint.
  // False when the job was already final (its first outcome stands).
  bool finish_job(std::uint64_t job_id, v1::JobState state, std::string_view message);

  // Stores the summary and the whole series and marks the job done, in one transaction.
  // Series rows already stored under the same seq are replaced by these.
  void store_result(std::uint64_t job_id, const v1::Summary& summary,
                    const std::vector<v1::SeriesPoint>& series);
  std::optional<v1::Summary> result_summary(std::uint64_t job_id);
  // The series, evenly thinned to at most max_points rows (first and last kept; 0 = all).
  SeriesPage series(std::uint64_t job_id, std::uint32_t max_points = 0);

 private:
  std::vector<std::string> tags_of(std::uint64_t job_id);
  v1::Job read_job(const Statement& row);

  Database& db_;
};

}  // namespace meniscus::storage
