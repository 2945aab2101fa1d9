#pragma once
// What the Slurm executor says to Slurm and reads back: the batch script of a job, and the
// parsing of sbatch, squeue and scontrol output. The commands run through run_child (no shell);
// the text handling is pure, so that it is unit-tested without a cluster.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace meniscus::daemon {

struct SlurmSettings {
  std::string partition;  // empty: the cluster's default
  std::string account;    // empty: the user's default
  int cpus_per_job = 1;
  // Lines added as they are after the project's own #SBATCH lines ("#SBATCH --qos=short").
  std::vector<std::string> extra_sbatch_lines;
  // Time limit = quoted CPU seconds / cpus x margin, rounded up to whole minutes, at least the
  // floor. A job that still hits the limit resumes from its checkpoint with twice the limit.
  double time_limit_margin = 3;
  int min_time_limit_min = 5;
  // The worker is told this long before the limit (SIGTERM), to checkpoint and stop.
  int checkpoint_warning_s = 90;
  std::string command_prefix;  // e.g. a path holding sbatch; empty: from PATH
};

// The batch script of one job: its #SBATCH lines, then `exec` of the worker (so Slurm's signals
// reach the worker itself, and no child outlives a killed batch shell).
struct BatchJob {
  std::uint64_t job_id = 0;
  std::string name;                      // empty: slurm_job_name(job_id)
  std::string job_dir;                   // on the shared filesystem
  std::vector<std::string> worker_argv;  // the program and its arguments
  int time_limit_min = 5;
};
std::string batch_script(const BatchJob& job, const SlurmSettings& settings);

// The Slurm job name of a meniscusd job ("meniscus-<id>"): it tells ours from a job that got the
// same Slurm id after Slurm lost its state.
std::string slurm_job_name(std::uint64_t job_id);

// The time limit of a job quoted at `predicted_cpu_s` on `attempt` (1 = first): minutes.
int time_limit_minutes(double predicted_cpu_s, int attempt, const SlurmSettings& settings);

// A POSIX shell word that stands for `text` exactly.
std::string shell_quoted(const std::string& text);

// `sbatch --parsable` prints "ID" or "ID;CLUSTER".
std::optional<std::uint64_t> parse_sbatch_id(const std::string& out);

// `squeue -h -o '%i %T %j'`: job id -> state and job name.
struct SlurmQueueEntry {
  std::string state;
  std::string name;
};
std::map<std::uint64_t, SlurmQueueEntry> parse_squeue(const std::string& out);

// `scontrol show job -o ID`: the record's JobState, Reason and Restarts.
struct SlurmJobRecord {
  std::string state;
  std::string name;
  std::string reason;
  int restarts = 0;
};
std::optional<SlurmJobRecord> parse_scontrol_job(const std::string& out);

// States in which Slurm still owns the job (it may yet run, or runs).
bool slurm_state_is_active(const std::string& state);

// The commands themselves. Each throws std::runtime_error with Slurm's own message when the
// command fails (the controller unreachable, a bad option).
class SlurmCommands {
 public:
  explicit SlurmCommands(SlurmSettings settings) : settings_(std::move(settings)) {}
  const SlurmSettings& settings() const { return settings_; }

  std::uint64_t submit(const std::string& script_path) const;
  // The jobs Slurm still knows (queued, running, or ended within MinJobAge); others are absent.
  std::map<std::uint64_t, SlurmQueueEntry> queue(const std::vector<std::uint64_t>& ids) const;
  // nullopt when Slurm no longer knows the job (purged after MinJobAge).
  std::optional<SlurmJobRecord> show(std::uint64_t id) const;
  void cancel(std::uint64_t id) const;

 private:
  std::string program(const char* name) const;
  SlurmSettings settings_;
};

}  // namespace meniscus::daemon
