#include "worker_pool.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "background_write.hpp"
#include "job_messages.hpp"
#include "job_pricing.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/runner/series.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/job_store.hpp"
#include "resume_or_restart.hpp"
#include "storage_retry.hpp"

namespace meniscus::daemon {

using Clock = std::chrono::steady_clock;

WorkerPool::WorkerPool(const ExecutorParts& parts)
    : config_(parts.config),
      scheduler_(parts.scheduler),
      writer_(parts.writer),
      events_(parts.events),
      finisher_(parts.finisher) {}

WorkerPool::~WorkerPool() {
  join();
}

void WorkerPool::start() {
  for (int i = 0; i < config_.workers; ++i) threads_.emplace_back([this] { work(); });
}

void WorkerPool::join() {
  for (auto& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  threads_.clear();
}

void WorkerPool::work() {
  storage::Database reader = storage::Database::open(config_.db_path);
  while (auto assignment = scheduler_.take()) {
    try {
      run_job(*assignment, reader);
    } catch (const std::exception& e) {
      // Storage failed under the job: it stays as stored (running jobs resume on restart).
      spdlog::error("job {}: {}", assignment->job_id, e.what());
    }
    scheduler_.release(assignment->job_id);
  }
}

void WorkerPool::run_job(const Assignment& assignment, storage::Database& reader) {
  const std::uint64_t job_id = assignment.job_id;
  bool runnable = false;
  if (!write_until_stored(
          "job " + std::to_string(job_id) + ": its start", [this] { return scheduler_.stopping(); },
          [&] {
            runnable = writer_.run(
                [&](storage::Database& db) { return storage::JobStore(db).mark_running(job_id); });
          })) {
    return;  // stopping: it is still queued in the database
  }
  if (!runnable) return;  // cancelled between queue and start
  storage::JobStore reads(reader);
  const auto scene_json = reads.scene_json(job_id);
  const auto job = reads.find_job(job_id);
  if (!scene_json || !job) return;

  runner::RunOptions options;
  options.threads = config_.threads_per_job;
  try {
    // The model and calibration chosen at submission, also after a restart: newer ones could pick
    // another configuration than the one checked against the limits and checkpointed.
    options.accuracy_model = submitted_model(reader, *job);
  } catch (const JobModelMissing& e) {
    return finisher_.failed(job_id, e.what());
  }
  options.progress_interval_s = config_.progress_interval_s;
  options.checkpoint_interval_s = config_.checkpoint_interval_s;
  options.resume_from = reads.checkpoint(job_id);
  if (options.resume_from) {
    spdlog::info("job {} resumed from its checkpoint at strain {:.4g} (attempt {})", job_id,
                 job->checkpoint_strain(), job->attempts());
  } else if (assignment.resumed) {
    spdlog::info("job {} restarted from the beginning: it had no checkpoint (attempt {})", job_id,
                 job->attempts());
  } else {
    spdlog::info("job {} started", job_id);
  }

  const std::string progress_topic = bus::job_progress_topic(job_id);
  double strain_done = job->checkpoint_strain();
  Clock::time_point last_stored{};
  const auto store_interval = std::chrono::duration<double>(config_.progress_store_interval_s);
  Clock::time_point last_published{};
  const auto publish_interval = std::chrono::duration<double>(config_.progress_interval_s);
  options.on_progress = [&](const runner::Progress& progress) {
    strain_done = progress.strain;
    const auto now = Clock::now();
    // The engine may report more often than asked (each chunk of the preparation): the bus gets
    // at most one event per interval.
    if (now - last_published < publish_interval) return;
    last_published = now;
    v1::Event event;
    *event.mutable_job_progress() = job_progress(job_id, progress);
    const double fraction = event.job_progress().progress_fraction();
    events_.publish(progress_topic, std::move(event));
    if (now - last_stored >= store_interval) {
      last_stored = now;
      write_in_background(writer_, job_id, "progress", [=](storage::Database& db) {
        storage::JobStore(db).update_progress(job_id, fraction, progress.strain);
      });
    }
  };
  options.on_checkpoint = [&](const std::string& checkpoint) {
    write_in_background(writer_, job_id, "checkpoint",
                        [=, strain = strain_done](storage::Database& db) {
                          storage::JobStore(db).save_checkpoint(job_id, checkpoint, strain);
                        });
  };
  const auto control = assignment.control;
  options.poll_control = [control] { return control->control.load(); };

  runner::RunResult result;
  try {
    const v1::Scene scene = scene::parse_scene_json(*scene_json, "job scene");
    result = run_resuming(scene, options, job_id,
                          "stored in " + config_.db_path + " with job " + std::to_string(job_id));
  } catch (const InputError& e) {
    return finisher_.failed(job_id, std::string("invalid scene: ") + e.what());
  } catch (const NumericalError& e) {
    return finisher_.failed(job_id, std::string("numerical failure: ") + e.what());
  } catch (const std::exception& e) {
    return finisher_.failed(job_id, e.what());
  }

  const std::string& status = result.summary.status();
  if (status == "ok") {
    finisher_.done(job_id, result.summary, series_points(result.series));
  } else if (status == "cancelled") {
    finisher_.cancelled(job_id, "cancelled while running");
  } else if (status == "suspended" && control->control.load() == runner::Control::kSuspend) {
    // It stays `running` in the database, with the checkpoint just queued for storage: the next
    // start resumes it.
    spdlog::info("job {} suspended at strain {:.4g}; it resumes when meniscusd restarts", job_id,
                 strain_done);
  } else {
    finisher_.failed(job_id, status.empty() ? "the engine stopped without a status" : status);
  }
}

}  // namespace meniscus::daemon
