#include "worker_mode.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "job_folder.hpp"
#include "job_messages.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/runner/calibrate.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/v1/executor.pb.h"
#include "resume_or_restart.hpp"
#include "shutdown_signal.hpp"

namespace meniscus::daemon {
namespace {

using Clock = std::chrono::steady_clock;

v1::WorkerOutcome failed_outcome(std::uint64_t job_id, const std::string& message) {
  v1::WorkerOutcome outcome;
  outcome.set_job_id(job_id);
  outcome.set_status("failed");
  outcome.set_message(message);
  return outcome;
}

// Raised by SIGTERM or SIGINT (Slurm's warning before the time limit, a preemption, a cancel).
// Constructed before any thread, so that the signals reach its own thread only; that thread
// shares the state, so it may outlive the worker function until the process ends.
class StopOnSignal {
 public:
  StopOnSignal() {
    std::thread([state = state_] {
      const int signal = state->signals.wait();
      spdlog::info("signal {}: stopping", signal);
      state->stop = true;
    }).detach();
  }
  bool requested() const { return state_->stop.load(); }

 private:
  struct State {
    ShutdownSignal signals;
    std::atomic<bool> stop{false};
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

}  // namespace

int run_worker(const std::filesystem::path& job_dir) {
  const StopOnSignal stop;
  const JobFolder folder(job_dir);
  const auto stored_request = folder.read_message<v1::WorkerRequest>(JobFolder::kRequest);
  if (!stored_request)
    throw std::runtime_error("no job request at " + folder.file(JobFolder::kRequest).string());
  const v1::WorkerRequest& request = *stored_request;
  const std::uint64_t job_id = request.job_id();

  runner::RunOptions options;
  options.threads = static_cast<int>(std::max(request.threads(), 1u));
  if (request.has_accuracy_model()) options.accuracy_model = request.accuracy_model();
  options.checkpoint_interval_s = request.checkpoint_interval_s();
  options.progress_interval_s = request.progress_interval_s();
  options.resume_from = folder.read(JobFolder::kCheckpoint);
  spdlog::info("job {} {} in {}", job_id,
               options.resume_from ? "resumes from its checkpoint" : "starts", job_dir.string());

  Clock::time_point last_written{};
  const auto write_interval = std::chrono::duration<double>(request.progress_interval_s());
  options.on_progress = [&](const runner::Progress& progress) {
    const auto now = Clock::now();
    if (now - last_written < write_interval) return;
    last_written = now;
    try {
      folder.write(JobFolder::kProgress, job_progress(job_id, progress));
    } catch (const std::exception& e) {
      spdlog::warn("job {}: progress not written: {}", job_id, e.what());
    }
  };
  // A checkpoint that cannot be written stops the job: going on would lose its work at the next
  // interruption without anyone knowing.
  options.on_checkpoint = [&](const std::string& bytes) {
    folder.write(JobFolder::kCheckpoint, bytes);
  };
  options.poll_control = [&stop] {
    return stop.requested() ? runner::Control::kSuspend : runner::Control::kContinue;
  };

  runner::RunResult result;
  try {
    const v1::Scene scene = scene::parse_scene_json(request.scene_json(), "job scene");
    result = run_resuming(scene, options, job_id, folder.file(JobFolder::kCheckpoint).string());
  } catch (const InputError& e) {
    folder.write(JobFolder::kOutcome,
                 failed_outcome(job_id, std::string("invalid scene: ") + e.what()));
    return 0;
  } catch (const NumericalError& e) {
    folder.write(JobFolder::kOutcome,
                 failed_outcome(job_id, std::string("numerical failure: ") + e.what()));
    return 0;
  }
  const std::string& status = result.summary.status();
  if (status == "suspended") {
    spdlog::info("job {} stopped after its checkpoint", job_id);
    return kWorkerStopped;
  }
  if (status != "ok") {
    folder.write(JobFolder::kOutcome,
                 failed_outcome(job_id, status.empty() ? "no status" : status));
    return 0;
  }
  v1::WorkerOutcome outcome;
  outcome.set_job_id(job_id);
  outcome.set_status("ok");
  *outcome.mutable_summary() = result.summary;
  for (auto& point : series_points(result.series)) *outcome.add_series() = std::move(point);
  folder.write(JobFolder::kOutcome, outcome);
  spdlog::info("job {} done", job_id);
  return 0;
}

int run_calibration_worker(const std::filesystem::path& dir) {
  const StopOnSignal stop;
  const JobFolder folder(dir);
  try {
    const v1::CostCalibration calibration = runner::measure_cost_calibration(
        accuracy::default_model(),
        [](const std::string& label, double cpu_s) {
          spdlog::info("benchmark {}: {:.2f} CPU s", label, cpu_s);
        },
        [&stop] { return stop.requested(); });
    folder.write(JobFolder::kCalibration, accuracy::calibration_to_json(calibration));
  } catch (const runner::CalibrationStopped&) {
    return kWorkerStopped;
  }
  spdlog::info("cost calibration written to {}", folder.file(JobFolder::kCalibration).string());
  return 0;
}

}  // namespace meniscus::daemon
