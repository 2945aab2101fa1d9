#pragma once
// A job resumes from its checkpoint; one that does not read back (corrupt, cut short, another
// scene's) is reported by name and the job starts again from the beginning: the time it had run
// is lost, not the job.
#include <cstdint>
#include <string>

#include "meniscus/runner/runner.hpp"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::daemon {

// `checkpoint_name` says where the checkpoint lives (its file, or the database and job), for
// the log line. Throws what run_scene throws for anything else.
runner::RunResult run_resuming(const v1::Scene& scene, runner::RunOptions options,
                               std::uint64_t job_id, const std::string& checkpoint_name);

}  // namespace meniscus::daemon
