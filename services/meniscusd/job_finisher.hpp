#pragma once
// How a job ends, whichever executor ran it (the local worker pool or Slurm): the result or the
// final state stored through the writer, job/<id>/done published, and the result observer (the
// twin's comparator) told. One place, so that both executors end jobs the same way.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "event_publisher.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/bus.pb.h"
#include "meniscus/v1/result.pb.h"

namespace meniscus::daemon {

using ResultObserver = std::function<void(std::uint64_t job_id, const v1::Summary&)>;
using EndObserver = std::function<void(std::uint64_t job_id)>;

class JobFinisher {
 public:
  JobFinisher(storage::Writer& writer, EventPublisher& events) : writer_(writer), events_(events) {}

  // Called after a job's result is stored and published. Set before any job runs.
  void set_result_observer(ResultObserver observer) { result_observer_ = std::move(observer); }
  // Called after any final state is stored (done, failed, cancelled). Set before any job runs.
  void set_end_observer(EndObserver observer) { end_observer_ = std::move(observer); }
  // While the disk is full an outcome is retried until stored or until this says the daemon
  // stops (storage_retry.hpp). Set before any job runs.
  void set_stopping(std::function<bool()> stopping) { stopping_ = std::move(stopping); }

  // Each stores the outcome (retrying through a full disk), then publishes it.
  void done(std::uint64_t job_id, const v1::Summary& summary,
            const std::vector<v1::SeriesPoint>& series);
  void failed(std::uint64_t job_id, const std::string& message);
  void cancelled(std::uint64_t job_id, const std::string& message);

 private:
  // Runs `write` on the writer until stored; false: the daemon stopped first.
  bool store(std::uint64_t job_id, const char* what,
             const std::function<void(storage::Database&)>& write);
  void publish_done(std::uint64_t job_id, v1::JobState state, const std::string& message,
                    const v1::Summary* summary);

  storage::Writer& writer_;
  EventPublisher& events_;
  ResultObserver result_observer_;
  EndObserver end_observer_;
  std::function<bool()> stopping_ = [] { return false; };
};

}  // namespace meniscus::daemon
