#pragma once
// Which job runs next, and what the running ones are told: the queue (interrupted jobs first, then
// priority, then FIFO) and the control flag of each running job, under one lock so that a cancel
// can never fall between "taken from the queue" and "running".
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <tuple>

#include "meniscus/runner/runner.hpp"

namespace meniscus::daemon {

// What a running job polls (runner::RunOptions::poll_control).
struct JobControl {
  std::atomic<runner::Control> control{runner::Control::kContinue};
};

struct Assignment {
  std::uint64_t job_id = 0;
  bool resumed = false;  // it was running when the daemon last stopped
  std::shared_ptr<JobControl> control;
};

enum class CancelOutcome {
  kDequeued,   // it was waiting: it will never run
  kSignalled,  // it is running: its worker will stop it and mark it cancelled
  kNotHere,    // neither queued nor running here (finished, or unknown)
};

class Scheduler {
 public:
  void enqueue(std::uint64_t job_id, int priority, bool resumed = false);

  // Blocks until a job is queued (and returns it, now running) or shutdown() was called.
  std::optional<Assignment> take();
  // The worker is done with the job (whatever its outcome).
  void release(std::uint64_t job_id);

  CancelOutcome cancel(std::uint64_t job_id);
  // Moves a queued job to its place for `priority`; false when it is not queued here.
  bool reprioritize(std::uint64_t job_id, int priority);

  // No more jobs are handed out; running ones are told to suspend (checkpoint and return).
  void shutdown();

  bool stopping() const;
  std::size_t queued_count() const;
  std::size_t running_count() const;

 private:
  // Ordered: resumed first, then higher priority, then lower id (earlier submission).
  using Key = std::tuple<int, int, std::uint64_t>;
  static Key key_of(std::uint64_t job_id, int priority, bool resumed) {
    return {resumed ? 0 : 1, -priority, job_id};
  }

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::set<Key> queue_;
  std::map<std::uint64_t, Key> queued_by_id_;
  std::map<std::uint64_t, std::shared_ptr<JobControl>> running_;
  bool shutting_down_ = false;
};

}  // namespace meniscus::daemon
