#pragma once
// Cancelling a job wherever it is, for CancelJob and CancelCampaign alike.
#include <cstdint>

#include "meniscus/storage/writer.hpp"
#include "scheduler.hpp"

namespace meniscus::daemon {

// A queued job is dequeued and marked cancelled now; a running one is told to stop (its executor
// marks it cancelled once it has); a final one stays as it is.
void request_cancel(Scheduler& scheduler, storage::Writer& writer, std::uint64_t job_id);

}  // namespace meniscus::daemon
