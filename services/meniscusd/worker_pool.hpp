#pragma once
// The workers: each takes the next job from the scheduler and runs it with runner::run_scene,
// publishing progress, storing checkpoints and finally the result or the failure.
#include <cstdint>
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
};

}  // namespace meniscus::daemon
