#include "scheduler.hpp"

namespace meniscus::daemon {

void Scheduler::enqueue(std::uint64_t job_id, int priority, bool resumed) {
  {
    std::lock_guard lock(mutex_);
    if (queued_by_id_.contains(job_id) || running_.contains(job_id)) return;
    const Key key = key_of(job_id, priority, resumed);
    queue_.insert(key);
    queued_by_id_.emplace(job_id, key);
  }
  wake_.notify_one();
}

std::optional<Assignment> Scheduler::take() {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return shutting_down_ || !queue_.empty(); });
  if (shutting_down_) return std::nullopt;
  const Key key = *queue_.begin();
  queue_.erase(queue_.begin());
  const std::uint64_t job_id = std::get<2>(key);
  queued_by_id_.erase(job_id);
  auto control = std::make_shared<JobControl>();
  running_.emplace(job_id, control);
  return Assignment{job_id, std::get<0>(key) == 0, std::move(control)};
}

void Scheduler::release(std::uint64_t job_id) {
  std::lock_guard lock(mutex_);
  running_.erase(job_id);
}

CancelOutcome Scheduler::cancel(std::uint64_t job_id) {
  std::lock_guard lock(mutex_);
  if (const auto queued = queued_by_id_.find(job_id); queued != queued_by_id_.end()) {
    queue_.erase(queued->second);
    queued_by_id_.erase(queued);
    return CancelOutcome::kDequeued;
  }
  if (const auto running = running_.find(job_id); running != running_.end()) {
    // A suspend (shutdown) wins over a cancel: the cancel is then lost with the process, and the
    // job resumes on restart; the client sees it still running and may cancel again.
    auto expected = runner::Control::kContinue;
    running->second->control.compare_exchange_strong(expected, runner::Control::kCancel);
    return CancelOutcome::kSignalled;
  }
  return CancelOutcome::kNotHere;
}

bool Scheduler::stopping() const {
  std::lock_guard lock(mutex_);
  return shutting_down_;
}

bool Scheduler::reprioritize(std::uint64_t job_id, int priority) {
  std::lock_guard lock(mutex_);
  const auto queued = queued_by_id_.find(job_id);
  if (queued == queued_by_id_.end()) return false;
  const bool resumed = std::get<0>(queued->second) == 0;
  queue_.erase(queued->second);
  queued->second = key_of(job_id, priority, resumed);
  queue_.insert(queued->second);
  return true;
}

void Scheduler::shutdown() {
  {
    std::lock_guard lock(mutex_);
    shutting_down_ = true;
    for (auto& [job_id, control] : running_) {
      // A job already told to cancel keeps that order: it is about to be marked cancelled.
      auto expected = runner::Control::kContinue;
      control->control.compare_exchange_strong(expected, runner::Control::kSuspend);
    }
  }
  wake_.notify_all();
}

std::size_t Scheduler::queued_count() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

std::size_t Scheduler::running_count() const {
  std::lock_guard lock(mutex_);
  return running_.size();
}

}  // namespace meniscus::daemon
