#include "worker_pool.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "meniscus/bus/framing.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/runner/series.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/accuracy_model_store.hpp"
#include "meniscus/storage/job_store.hpp"

namespace meniscus::daemon {
namespace {

using Clock = std::chrono::steady_clock;

v1::Event progress_event(std::uint64_t job_id, const runner::Progress& progress) {
  v1::Event event;
  v1::JobProgress& body = *event.mutable_job_progress();
  body.set_job_id(job_id);
  body.set_phase(progress.phase);
  body.set_step(progress.step);
  body.set_strain(progress.strain);
  body.set_target_strain(progress.target_strain);
  body.set_steps_per_s(progress.steps_per_s);
  body.set_eta_s(progress.eta_s);
  body.set_mu_eff(progress.mu_eff);
  body.set_solid_fraction(progress.solid_fraction);
  body.set_progress_fraction(progress.target_strain > 0 ? progress.strain / progress.target_strain
                                                        : 0.0);
  return event;
}

// A write nobody waits for (progress, periodic checkpoints): its failure is logged, not lost.
template <class Task>
void write_in_background(storage::Writer& writer, std::uint64_t job_id, const char* what,
                         Task task) {
  try {
    writer.submit([job_id, what, task = std::move(task)](storage::Database& db) {
      try {
        task(db);
      } catch (const std::exception& e) {
        spdlog::error("job {}: storing the {} failed: {}", job_id, what, e.what());
      }
    });
  } catch (const storage::StorageError& e) {
    spdlog::warn("job {}: {} not stored: {}", job_id, what, e.what());
  }
}

}  // namespace

WorkerPool::WorkerPool(const DaemonConfig& config, Scheduler& scheduler, storage::Writer& writer,
                       EventPublisher& events)
    : config_(config), scheduler_(scheduler), writer_(writer), events_(events) {}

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
  if (!writer_.run(
          [&](storage::Database& db) { return storage::JobStore(db).mark_running(job_id); })) {
    return;  // cancelled between queue and start
  }
  storage::JobStore reads(reader);
  const auto scene_json = reads.scene_json(job_id);
  const auto job = reads.find_job(job_id);
  if (!scene_json || !job) return;

  runner::RunOptions options;
  options.threads = config_.threads_per_job;
  if (job->accuracy_model_id() != 0) {
    // The model chosen at submission, also after a restart: a newer one could pick another
    // configuration than the one checked against the limits and checkpointed.
    auto stored = storage::AccuracyModelStore(reader).find(job->accuracy_model_id());
    if (!stored) return fail_job(job_id, "its " + job->accuracy_model() + " is not stored");
    options.accuracy_model = std::move(*stored->mutable_model());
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
    v1::Event event = progress_event(job_id, progress);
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
    result = runner::run_scene(scene, options);
  } catch (const InputError& e) {
    return fail_job(job_id, std::string("invalid scene: ") + e.what());
  } catch (const NumericalError& e) {
    return fail_job(job_id, std::string("numerical failure: ") + e.what());
  } catch (const std::exception& e) {
    return fail_job(job_id, e.what());
  }

  const std::string& status = result.summary.status();
  if (status == "ok") {
    std::vector<v1::SeriesPoint> series;
    series.reserve(result.series.size());
    for (std::size_t i = 0; i < result.series.size(); ++i) {
      series.push_back(runner::to_series_point(result.series[i], static_cast<std::uint32_t>(i)));
    }
    writer_.run([&](storage::Database& db) {
      storage::JobStore(db).store_result(job_id, result.summary, series);
    });
    spdlog::info("job {} done: mu_eff {:.4f} +- {:.4f}, phi {:.4f} +- {:.4f}, {:.1f} s", job_id,
                 result.summary.mu_eff(), result.summary.mu_eff_err(),
                 result.summary.solid_fraction(), result.summary.solid_fraction_err(),
                 result.summary.wall_s());
    publish_done(job_id, v1::JOB_STATE_DONE, "", &result.summary);
    if (result_observer_) {
      try {
        result_observer_(job_id, result.summary);
      } catch (const std::exception& e) {
        spdlog::error("job {}: result observer: {}", job_id, e.what());
      }
    }
  } else if (status == "cancelled") {
    writer_.run([&](storage::Database& db) {
      return storage::JobStore(db).finish_job(job_id, v1::JOB_STATE_CANCELLED,
                                              "cancelled while running");
    });
    spdlog::info("job {} cancelled at strain {:.4g}", job_id, strain_done);
    publish_done(job_id, v1::JOB_STATE_CANCELLED, "cancelled while running", nullptr);
  } else if (status == "suspended" && control->control.load() == runner::Control::kSuspend) {
    // It stays `running` in the database, with the checkpoint just queued for storage: the next
    // start resumes it.
    spdlog::info("job {} suspended at strain {:.4g}; it resumes when meniscusd restarts", job_id,
                 strain_done);
  } else {
    fail_job(job_id, status.empty() ? "the engine stopped without a status" : status);
  }
}

void WorkerPool::fail_job(std::uint64_t job_id, const std::string& message) {
  writer_.run([&](storage::Database& db) {
    return storage::JobStore(db).finish_job(job_id, v1::JOB_STATE_FAILED, message);
  });
  spdlog::warn("job {} failed: {}", job_id, message);
  publish_done(job_id, v1::JOB_STATE_FAILED, message, nullptr);
}

void WorkerPool::publish_done(std::uint64_t job_id, v1::JobState state, const std::string& message,
                              const v1::Summary* summary) {
  v1::Event event;
  v1::JobDone& done = *event.mutable_job_done();
  done.set_job_id(job_id);
  done.set_state(state);
  done.set_message(message);
  if (summary != nullptr) *done.mutable_summary() = *summary;
  events_.publish(bus::job_done_topic(job_id), std::move(event));
}

}  // namespace meniscus::daemon
