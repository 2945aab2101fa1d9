#pragma once
// Runs a program (Slurm's sbatch, squeue, scontrol, scancel) without a shell: arguments are
// passed as they are, so a job name or a path can never become a command. Spawned with
// posix_spawnp, which is safe in a daemon with running threads (no fork of the whole process).
#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace meniscus::daemon {

struct ChildResult {
  int exit_code = -1;  // the program's exit status; -1 when it did not exit (signal, timeout)
  bool timed_out = false;
  std::string out;
  std::string err;
  bool ok() const { return exit_code == 0 && !timed_out; }
};

// Runs argv[0] (looked up in PATH) with argv[1..], `input` on its standard input; kills it once
// `timeout` has passed. Throws std::runtime_error when it cannot be started at all.
ChildResult run_child(const std::vector<std::string>& argv, std::chrono::milliseconds timeout,
                      std::string_view input = {});

}  // namespace meniscus::daemon
