#pragma once
// The Slurm executor (`--executor slurm`): each job the scheduler hands out becomes an sbatch job
// whose worker (`meniscusd worker`, worker_mode.hpp) runs it on a compute node from its folder on
// the spool. A poller follows the folders (progress, outcome) and Slurm's queue (squeue, then
// scontrol for a job that left it) and ends each job through the JobFinisher, as local workers
// do. A job that Slurm stopped without an outcome (time limit, node failure, preemption, a kill)
// is submitted again and resumes from its checkpoint, up to --slurm-max-attempts; one that failed
// for a physics reason has an outcome and is not.
//
// Slurm jobs outlive the daemon: on shutdown the executor stops watching, the jobs stay
// `running` in the database, and the next start finds them again by the Slurm id kept in their
// folder (slurm.id) and the job name (meniscus-<id>).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "executor_parts.hpp"
#include "job_folder.hpp"
#include "meniscus/storage/database.hpp"
#include "slurm_commands.hpp"

namespace meniscus::daemon {

class SlurmExecutor {
 public:
  explicit SlurmExecutor(const ExecutorParts& parts);
  ~SlurmExecutor();  // join(); the threads and the mutex make it neither copyable nor movable

  void start();
  // Ends the dispatcher (once Scheduler::shutdown() was called) and the poller; Slurm's jobs run
  // on and are picked up again at the next start.
  void join();

 private:
  struct Tracked {
    std::uint64_t job_id = 0;
    std::uint64_t slurm_id = 0;
    int attempt = 1;
    double predicted_cpu_s = 0;
    std::shared_ptr<JobControl> control;
    bool cancel_sent = false;
    std::string slurm_state;
    std::string last_progress;  // the progress file's bytes last published
    std::chrono::steady_clock::time_point progress_stored{};
  };

  void dispatch();
  // Submits the job, or follows it again when an earlier run of the daemon submitted it; a job
  // that cannot be submitted is failed with the reason.
  void take_over_or_fail(const Assignment& assignment, storage::Database& reader);
  void take_over(const Assignment& assignment, storage::Database& reader);
  // Writes the request and the batch script and submits; false when the job could not be
  // submitted (it is then failed with Slurm's message).
  bool submit(Tracked& job, const JobFolder& folder);
  void poll();
  void poll_once();
  // True when the job has ended (and was released).
  bool follow(Tracked& job, const std::optional<std::map<std::uint64_t, SlurmQueueEntry>>& queue);
  void publish_progress(Tracked& job, const JobFolder& folder);
  bool finish_from_outcome(Tracked& job, const JobFolder& folder);
  void end(Tracked& job, const JobFolder& folder);
  std::vector<std::string> worker_argv(const JobFolder& folder) const;

  const DaemonConfig& config_;
  Scheduler& scheduler_;
  storage::Writer& writer_;
  EventPublisher& events_;
  JobFinisher& finisher_;
  const MachineCalibration& calibration_;
  SlurmCommands slurm_;
  std::string spool_;

  std::mutex mutex_;  // tracked_ and stopping_
  std::condition_variable wake_;
  std::map<std::uint64_t, Tracked> tracked_;
  bool stopping_ = false;
  std::thread dispatcher_;
  std::thread poller_;
};

// The spool of a configuration: --spool, or the database path + ".spool".
std::string spool_folder(const DaemonConfig& config);
// The meniscusd that batch scripts run: --worker-command, or this one.
std::string worker_program(const DaemonConfig& config);

}  // namespace meniscus::daemon
