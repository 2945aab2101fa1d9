#include "slurm_executor.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "background_write.hpp"
#include "job_pricing.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/v1/executor.pb.h"

namespace meniscus::daemon {
namespace {

using Clock = std::chrono::steady_clock;

std::optional<std::uint64_t> read_slurm_id(const JobFolder& folder) {
  const auto text = folder.read(JobFolder::kSlurmId);
  if (!text) return std::nullopt;
  return parse_sbatch_id(*text);
}

}  // namespace

std::string spool_folder(const DaemonConfig& config) {
  const std::string spool = config.spool.empty() ? config.db_path + ".spool" : config.spool;
  // Absolute: the batch script runs in another working folder, on another machine.
  return std::filesystem::absolute(spool).lexically_normal().string();
}

std::string worker_program(const DaemonConfig& config) {
  if (!config.worker_command.empty()) return config.worker_command;
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

SlurmExecutor::SlurmExecutor(const ExecutorParts& parts)
    : config_(parts.config),
      scheduler_(parts.scheduler),
      writer_(parts.writer),
      events_(parts.events),
      finisher_(parts.finisher),
      calibration_(parts.calibration),
      slurm_(parts.config.slurm),
      spool_(spool_folder(parts.config)) {
  std::error_code error;
  std::filesystem::create_directories(spool_, error);
  if (error) throw std::runtime_error("cannot create the spool " + spool_ + ": " + error.message());
}

SlurmExecutor::~SlurmExecutor() {
  join();
}

void SlurmExecutor::start() {
  dispatcher_ = std::thread([this] { dispatch(); });
  poller_ = std::thread([this] { poll(); });
}

void SlurmExecutor::join() {
  if (dispatcher_.joinable()) dispatcher_.join();  // ends once the scheduler shuts down
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (poller_.joinable()) poller_.join();
}

std::vector<std::string> SlurmExecutor::worker_argv(const JobFolder& folder) const {
  return {worker_program(config_), "worker", "--job-dir", folder.path().string()};
}

void SlurmExecutor::dispatch() {
  storage::Database reader = storage::Database::open(config_.db_path);
  for (auto next = scheduler_.take(); next; next = scheduler_.take())
    take_over_or_fail(*next, reader);
}

void SlurmExecutor::take_over_or_fail(const Assignment& assignment, storage::Database& reader) {
  try {
    take_over(assignment, reader);
  } catch (const std::exception& e) {
    finisher_.failed(assignment.job_id, std::string("not submitted to Slurm: ") + e.what());
    scheduler_.release(assignment.job_id);
  }
}

void SlurmExecutor::take_over(const Assignment& assignment, storage::Database& reader) {
  const std::uint64_t job_id = assignment.job_id;
  if (!writer_.run(
          [&](storage::Database& db) { return storage::JobStore(db).mark_running(job_id); })) {
    scheduler_.release(job_id);  // cancelled between queue and start
    return;
  }
  storage::JobStore reads(reader);
  const auto scene_json = reads.scene_json(job_id);
  const auto job = reads.find_job(job_id);
  if (!scene_json || !job) {
    scheduler_.release(job_id);
    return;
  }
  v1::WorkerRequest request;
  request.set_job_id(job_id);
  request.set_scene_json(*scene_json);
  request.set_threads(static_cast<std::uint32_t>(config_.slurm.cpus_per_job));
  request.set_checkpoint_interval_s(config_.checkpoint_interval_s);
  request.set_progress_interval_s(config_.progress_interval_s);
  const v1::CostAndErrorModel model = submitted_model(reader, *job);
  *request.mutable_accuracy_model() = model;

  Tracked tracked;
  tracked.job_id = job_id;
  tracked.control = assignment.control;
  // What the job will cost, for its time limit: its configuration priced with the partition's
  // calibration as it is now.
  tracked.predicted_cpu_s = predicted_job_cpu_s(scene::parse_scene_json(*scene_json, "job scene"),
                                                model, calibration_.in_use().calibration);
  const JobFolder folder(spool_, job_id);
  folder.create();

  // A job this daemon (or its previous run) already submitted: follow it, do not submit again.
  if (const auto slurm_id = read_slurm_id(folder)) {
    tracked.slurm_id = *slurm_id;
    spdlog::info("job {}: following Slurm job {} again", job_id, *slurm_id);
  } else {
    if (!folder.read(JobFolder::kCheckpoint)) {
      // Interrupted under the local executor: its checkpoint moves to the spool.
      if (const auto checkpoint = reads.checkpoint(job_id))
        folder.write(JobFolder::kCheckpoint, *checkpoint);
    }
    folder.write(JobFolder::kRequest, request);
    submit(tracked, folder);
  }
  {
    std::lock_guard lock(mutex_);
    tracked_[job_id] = std::move(tracked);
  }
  wake_.notify_all();
}

bool SlurmExecutor::submit(Tracked& job, const JobFolder& folder) {
  BatchJob batch;
  batch.job_id = job.job_id;
  batch.job_dir = folder.path().string();
  batch.worker_argv = worker_argv(folder);
  batch.time_limit_min = time_limit_minutes(job.predicted_cpu_s, job.attempt, config_.slurm);
  folder.write(JobFolder::kBatchScript, batch_script(batch, config_.slurm));
  job.slurm_id = slurm_.submit(folder.file(JobFolder::kBatchScript).string());
  folder.write(JobFolder::kSlurmId, std::to_string(job.slurm_id) + "\n");
  job.slurm_state.clear();
  spdlog::info("job {} submitted to Slurm as {} (attempt {}, time limit {} min)", job.job_id,
               job.slurm_id, job.attempt, batch.time_limit_min);
  return true;
}

void SlurmExecutor::poll() {
  std::unique_lock lock(mutex_);
  const auto interval = std::chrono::duration<double>(config_.slurm_poll_interval_s);
  while (!stopping_) {
    wake_.wait_for(lock, interval, [this] { return stopping_; });
    if (stopping_) break;
    lock.unlock();
    try {
      poll_once();
    } catch (const std::exception& e) {
      spdlog::warn("Slurm executor: {}", e.what());
    }
    lock.lock();
  }
}

void SlurmExecutor::poll_once() {
  std::vector<std::uint64_t> job_ids;
  std::vector<std::uint64_t> slurm_ids;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, job] : tracked_) {
      job_ids.push_back(id);
      if (job.slurm_id != 0) slurm_ids.push_back(job.slurm_id);
    }
  }
  if (job_ids.empty()) return;
  std::optional<std::map<std::uint64_t, SlurmQueueEntry>> queue;
  try {
    queue = slurm_.queue(slurm_ids);
  } catch (const std::exception& e) {
    // The controller may be restarting: outcomes are still collected, states wait.
    spdlog::warn("Slurm's queue unreadable: {}", e.what());
  }
  for (const auto id : job_ids) {
    std::unique_lock lock(mutex_);
    auto it = tracked_.find(id);
    if (it == tracked_.end()) continue;
    Tracked job = it->second;
    lock.unlock();
    bool ended = false;
    try {
      ended = follow(job, queue);
    } catch (const std::exception& e) {
      spdlog::warn("job {} under Slurm: {}", id, e.what());
    }
    lock.lock();
    if (ended)
      tracked_.erase(id);
    else
      tracked_[id] = std::move(job);
  }
}

bool SlurmExecutor::follow(Tracked& job,
                           const std::optional<std::map<std::uint64_t, SlurmQueueEntry>>& queue) {
  const JobFolder folder(spool_, job.job_id);
  if (finish_from_outcome(job, folder)) return true;
  publish_progress(job, folder);
  const bool cancel = job.control->control.load() == runner::Control::kCancel;
  if (cancel && !job.cancel_sent) {
    slurm_.cancel(job.slurm_id);
    job.cancel_sent = true;
    spdlog::info("job {}: scancel {}", job.job_id, job.slurm_id);
  }
  if (!queue) return false;

  std::string state;
  const auto entry = queue->find(job.slurm_id);
  // Slurm numbers jobs afresh when its state is lost: the name tells ours from another's.
  if (entry != queue->end() && entry->second.name == slurm_job_name(job.job_id))
    state = entry->second.state;
  if (!state.empty() && slurm_state_is_active(state)) {
    if (state != job.slurm_state) spdlog::info("job {}: Slurm {}", job.job_id, state);
    job.slurm_state = state;
    return false;
  }
  // It left Slurm: an outcome written just before it did is still the result.
  if (finish_from_outcome(job, folder)) return true;
  if (job.cancel_sent || cancel) {
    finisher_.cancelled(job.job_id, "cancelled while running");
    end(job, folder);
    return true;
  }
  const std::string how = state.empty() ? "left Slurm's records" : "ended " + state;
  if (job.attempt >= config_.slurm_max_attempts) {
    finisher_.failed(job.job_id, "stopped by Slurm " + std::to_string(job.attempt) +
                                     " times without finishing (the last " + how + ")");
    end(job, folder);
    return true;
  }
  spdlog::warn("job {}: Slurm job {} {} without a result; submitting again from its checkpoint",
               job.job_id, job.slurm_id, how);
  ++job.attempt;
  submit(job, folder);
  return false;
}

void SlurmExecutor::publish_progress(Tracked& job, const JobFolder& folder) {
  // Unchanged bytes: nothing new to publish, and nothing to parse.
  auto bytes = folder.read(JobFolder::kProgress);
  if (!bytes || *bytes == job.last_progress) return;
  v1::Event event;
  if (!event.mutable_job_progress()->ParseFromString(*bytes))
    throw std::runtime_error(folder.file(JobFolder::kProgress).string() + " is not readable");
  job.last_progress = std::move(*bytes);
  const v1::JobProgress progress = event.job_progress();
  events_.publish(bus::job_progress_topic(job.job_id), std::move(event));
  const auto now = Clock::now();
  if (now - job.progress_stored < std::chrono::duration<double>(config_.progress_store_interval_s))
    return;
  job.progress_stored = now;
  const std::uint64_t id = job.job_id;
  write_in_background(writer_, id, "progress", [id, p = progress](storage::Database& db) {
    storage::JobStore(db).update_progress(id, p.progress_fraction(), p.strain());
  });
}

bool SlurmExecutor::finish_from_outcome(Tracked& job, const JobFolder& folder) {
  const auto outcome = folder.read_message<v1::WorkerOutcome>(JobFolder::kOutcome);
  if (!outcome) return false;
  if (outcome->status() == "ok") {
    const std::vector<v1::SeriesPoint> series(outcome->series().begin(), outcome->series().end());
    finisher_.done(job.job_id, outcome->summary(), series);
  } else {
    finisher_.failed(job.job_id, outcome->message());
  }
  end(job, folder);
  return true;
}

void SlurmExecutor::end(Tracked& job, const JobFolder& folder) {
  try {
    folder.remove();  // the result is in the database now
  } catch (const std::exception& e) {
    spdlog::warn("job {}: {}", job.job_id, e.what());
  }
  scheduler_.release(job.job_id);
}

}  // namespace meniscus::daemon
