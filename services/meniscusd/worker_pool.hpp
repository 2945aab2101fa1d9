#pragma once
// The local executor: each worker takes the next job from the scheduler and runs it with
// runner::run_scene, publishing progress, storing checkpoints, and ends it through the
// JobFinisher (as the Slurm executor does).
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "executor_parts.hpp"
#include "meniscus/storage/database.hpp"

namespace meniscus::daemon {

class WorkerPool {
 public:
  explicit WorkerPool(const ExecutorParts& parts);
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();  // join()

  void start();
  // Waits for every worker to end; they end once Scheduler::shutdown() was called and their job
  // (if any) has suspended.
  void join();

 private:
  void work();
  void run_job(const Assignment& assignment, storage::Database& reader);

  const DaemonConfig& config_;
  Scheduler& scheduler_;
  storage::Writer& writer_;
  EventPublisher& events_;
  JobFinisher& finisher_;
  std::vector<std::thread> threads_;
};

}  // namespace meniscus::daemon
