#include "job_finisher.hpp"

#include <spdlog/spdlog.h>

#include "meniscus/bus/framing.hpp"
#include "meniscus/storage/job_store.hpp"
#include "storage_retry.hpp"

namespace meniscus::daemon {

bool JobFinisher::store(std::uint64_t job_id, const char* what,
                        const std::function<void(storage::Database&)>& write) {
  return write_until_stored("job " + std::to_string(job_id) + ": its " + what, stopping_,
                            [&] { writer_.run(write); });
}

void JobFinisher::done(std::uint64_t job_id, const v1::Summary& summary,
                       const std::vector<v1::SeriesPoint>& series) {
  if (!store(job_id, "result", [&](storage::Database& db) {
        storage::JobStore(db).store_result(job_id, summary, series);
      }))
    return;
  spdlog::info("job {} done: mu_eff {:.4f} +- {:.4f}, phi {:.4f} +- {:.4f}, {:.1f} s", job_id,
               summary.mu_eff(), summary.mu_eff_err(), summary.solid_fraction(),
               summary.solid_fraction_err(), summary.wall_s());
  publish_done(job_id, v1::JOB_STATE_DONE, "", &summary);
  if (!result_observer_) return;
  try {
    result_observer_(job_id, summary);
  } catch (const std::exception& e) {
    spdlog::error("job {}: result observer: {}", job_id, e.what());
  }
}

void JobFinisher::failed(std::uint64_t job_id, const std::string& message) {
  if (!store(job_id, "failure", [&](storage::Database& db) {
        storage::JobStore(db).finish_job(job_id, v1::JOB_STATE_FAILED, message);
      }))
    return;
  spdlog::warn("job {} failed: {}", job_id, message);
  publish_done(job_id, v1::JOB_STATE_FAILED, message, nullptr);
}

void JobFinisher::cancelled(std::uint64_t job_id, const std::string& message) {
  if (!store(job_id, "cancellation", [&](storage::Database& db) {
        storage::JobStore(db).finish_job(job_id, v1::JOB_STATE_CANCELLED, message);
      }))
    return;
  spdlog::info("job {} cancelled: {}", job_id, message);
  publish_done(job_id, v1::JOB_STATE_CANCELLED, message, nullptr);
}

void JobFinisher::publish_done(std::uint64_t job_id, v1::JobState state, const std::string& message,
                               const v1::Summary* summary) {
  v1::Event event;
  v1::JobDone& done = *event.mutable_job_done();
  done.set_job_id(job_id);
  done.set_state(state);
  done.set_message(message);
  if (summary != nullptr) *done.mutable_summary() = *summary;
  events_.publish(bus::job_done_topic(job_id), std::move(event));
  if (!end_observer_) return;
  try {
    end_observer_(job_id);
  } catch (const std::exception& e) {
    spdlog::error("job {}: end observer: {}", job_id, e.what());
  }
}

}  // namespace meniscus::daemon
