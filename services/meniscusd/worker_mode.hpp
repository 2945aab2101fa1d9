#pragma once
// `meniscusd worker --job-dir DIR`: one job run away from the daemon, on a Slurm compute node,
// from the request in its job folder (job_folder.hpp). It resumes from the folder's checkpoint
// when one is there, writes progress and checkpoints as it runs, and on SIGTERM (Slurm's warning
// before the time limit, a preemption, a cancel) checkpoints and stops.
#include <filesystem>

namespace meniscus::daemon {

// Exit codes: 0 the job ended for good (outcome.pb written: done, or failed for a physics reason
// another attempt would meet again); kWorkerStopped it was stopped by a signal after its
// checkpoint; 1 anything else (no outcome: the daemon's next attempt resumes).
inline constexpr int kWorkerStopped = 75;  // EX_TEMPFAIL

int run_worker(const std::filesystem::path& job_dir);

// `meniscusd worker --calibrate --job-dir DIR`: the cost calibration benchmark
// (runner/calibrate.hpp) on this node, written to DIR/calibration.json for the daemon
// (slurm_calibration.hpp). Exit codes as above, without an outcome file.
int run_calibration_worker(const std::filesystem::path& dir);

}  // namespace meniscus::daemon
