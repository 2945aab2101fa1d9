#pragma once
// The workers: each takes the next job from the scheduler and runs it with runner::run_scene,
// publishing progress, storing checkpoints and finally the result or the failure.
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "daemon_config.hpp"
#include "event_publisher.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "scheduler.hpp"

namespace meniscus::daemon {

class WorkerPool {
 public:
  WorkerPool(const DaemonConfig& config, Scheduler& scheduler, storage::Writer& writer,
             EventPublisher& events);
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();  // join()

  // Called on the worker's thread after a job's result is stored and job/<id>/done published
  // (the twin's comparator). Set before start().
  void set_result_observer(std::function<void(std::uint64_t, const v1::Summary&)> observer) {
    result_observer_ = std::move(observer);
  }

  void start();
  // Waits for every worker to end; they end once Scheduler::shutdown() was called and their job
  // (if any) has suspended.
  void join();

 private:
  void work();
  void run_job(const Assignment& assignment, storage::Database& reader);
  void fail_job(std::uint64_t job_id, const std::string& message);
  void publish_done(std::uint64_t job_id, v1::JobState state, const std::string& message,
                    const v1::Summary* summary);

  const DaemonConfig& config_;
  Scheduler& scheduler_;
  storage::Writer& writer_;
  EventPublisher& events_;
  std::vector<std::thread> threads_;
  std::function<void(std::uint64_t, const v1::Summary&)> result_observer_;
};

}  // namespace meniscus::daemon
