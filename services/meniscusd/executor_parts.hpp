#pragma once
// What an executor (the local worker pool or the Slurm executor) works with: the settings, the
// queue it takes jobs from, the writer, the events, and the finisher that ends its jobs.
#include "daemon_config.hpp"
#include "event_publisher.hpp"
#include "job_finisher.hpp"
#include "meniscus/storage/writer.hpp"
#include "scheduler.hpp"

namespace meniscus::daemon {

struct ExecutorParts {
  const DaemonConfig& config;
  Scheduler& scheduler;
  storage::Writer& writer;
  EventPublisher& events;
  JobFinisher& finisher;
};

}  // namespace meniscus::daemon
