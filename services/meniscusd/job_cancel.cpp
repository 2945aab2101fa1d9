#include "job_cancel.hpp"

#include <spdlog/spdlog.h>

#include "meniscus/storage/job_store.hpp"

namespace meniscus::daemon {

void request_cancel(Scheduler& scheduler, storage::Writer& writer, std::uint64_t job_id) {
  switch (scheduler.cancel(job_id)) {
    case CancelOutcome::kDequeued:
      writer.run([&](storage::Database& db) {
        return storage::JobStore(db).finish_job(job_id, v1::JOB_STATE_CANCELLED,
                                                "cancelled before it started");
      });
      spdlog::info("job {} cancelled while queued", job_id);
      break;
    case CancelOutcome::kSignalled:
      spdlog::info("job {}: cancel requested", job_id);
      break;
    case CancelOutcome::kNotHere:
      break;  // already final: cancelling again changes nothing
  }
}

}  // namespace meniscus::daemon
