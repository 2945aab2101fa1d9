#pragma once
// Following a job until it ends: progress from job/<id>/ events, and polling of the job when
// events stop coming (PUB drops, the daemon restarted, the job is still queued).
#include <cstdint>

#include "client_common.hpp"

namespace meniscus::cli {

// Prints progress on stderr and, at the end, one line about the outcome on stdout.
// Returns 0 when the job is done, 1 when it failed or was cancelled.
int watch_job(bus::Client& client, const ApiOptions& options, std::uint64_t job_id);

}  // namespace meniscus::cli
