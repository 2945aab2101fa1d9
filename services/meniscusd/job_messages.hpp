#pragma once
// A running job's progress and series as bus messages, for both executors: the local workers
// publish them, a Slurm worker writes them to its job folder.
#include <cstdint>
#include <vector>

#include "meniscus/runner/runner.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

v1::JobProgress job_progress(std::uint64_t job_id, const runner::Progress& progress);

// The rows numbered from 0 (SeriesPoint.seq is the row's index in the full series).
std::vector<v1::SeriesPoint> series_points(const std::vector<runner::SeriesRow>& rows);

}  // namespace meniscus::daemon
