#pragma once
// What an executor (the local worker pool or the Slurm executor) works with: the settings, the
// queue it takes jobs from, the writer, the events, the finisher that ends its jobs, and the cost
// calibration of the machine that runs them.
#include "daemon_config.hpp"
#include "event_publisher.hpp"
#include "job_finisher.hpp"
#include "machine_calibration.hpp"
#include "meniscus/storage/writer.hpp"
#include "scheduler.hpp"

namespace meniscus::daemon {

struct ExecutorParts {
  const DaemonConfig& config;
  Scheduler& scheduler;
  storage::Writer& writer;
  EventPublisher& events;
  JobFinisher& finisher;
  const MachineCalibration& calibration;  // of the machine the jobs run on
};

}  // namespace meniscus::daemon
