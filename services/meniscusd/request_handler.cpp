#include "request_handler.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "job_admission.hpp"
#include "job_cancel.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/job_store.hpp"
#include "refusal.hpp"
#include "storage_retry.hpp"

#ifndef MENISCUS_VERSION
#define MENISCUS_VERSION "dev"
#endif

namespace meniscus::daemon {
namespace {

constexpr std::size_t kMaxTags = 32;
constexpr std::size_t kMaxTagLength = 64;
constexpr std::uint32_t kDefaultListLimit = 1000;
constexpr std::uint32_t kMaxListLimit = 10000;

}  // namespace

RequestHandler::RequestHandler(const DaemonConfig& config, storage::Writer& writer,
                               Scheduler& scheduler, RunIngest* runs)
    : config_(config),
      writer_(writer),
      scheduler_(scheduler),
      runs_(runs),
      reader_(storage::Database::open(config.db_path)),
      models_(config.db_path, writer),
      keys_(config.db_path, writer),
      tomographies_(config.db_path, writer) {}

v1::Reply RequestHandler::handle(const v1::Request& request, const Peer& peer) {
  std::lock_guard lock(serial_);
  v1::Reply reply;
  reply.set_request_id(request.request_id());
  try {
    check_text(request.request_id(), kMaxNameLength, "request_id");
    const Caller caller = resolve_caller(request, peer, reader_);
    require_role(caller, request.body_case());
    switch (request.body_case()) {
      case v1::Request::kSubmitJob:
        *reply.mutable_submit_job() =
            submit_job(request.submit_job(), request.request_id(), caller.name);
        break;
      case v1::Request::kGetJob:
        *reply.mutable_get_job() = get_job(request.get_job());
        break;
      case v1::Request::kListJobs:
        *reply.mutable_list_jobs() = list_jobs(request.list_jobs());
        break;
      case v1::Request::kCancelJob:
        *reply.mutable_cancel_job() = cancel_job(request.cancel_job(), caller);
        break;
      case v1::Request::kSetJobPriority:
        *reply.mutable_set_job_priority() = set_job_priority(request.set_job_priority(), caller);
        break;
      case v1::Request::kGetResult:
        *reply.mutable_get_result() = get_result(request.get_result());
        break;
      case v1::Request::kPing:
        *reply.mutable_pong() = ping(caller);
        break;
      default:
        if (!handle_run_request(request, caller, reply) &&
            !models_.handle(request, caller.name, reply) &&
            !(twin_ != nullptr && twin_->handle(request, reply)) &&
            !(campaigns_ != nullptr && campaigns_->handle(request, caller, reply)) &&
            !keys_.handle(request, caller, reply) &&
            !tomographies_.handle(request, caller, reply)) {
          throw Refusal(v1::Error::UNKNOWN_BODY, "the request has no body this daemon knows");
        }
    }
  } catch (const Refusal& refusal) {
    // A message may quote the request (a name, a field's value): never its control bytes.
    *reply.mutable_error() =
        bus::make_error(refusal.code(), printable(refusal.what()), printable(refusal.field()));
  } catch (const storage::StorageError& e) {
    // A full disk passes: the client waits and resends, as for a daemon that restarts.
    const bool passing = is_passing_storage_failure(e);
    if (!passing) spdlog::error("request {}: {}", printable(request.request_id()), e.what());
    *reply.mutable_error() =
        bus::make_error(passing ? v1::Error::UNAVAILABLE : v1::Error::INTERNAL, e.what());
  } catch (const std::exception& e) {
    spdlog::error("request {}: {}", printable(request.request_id()), printable(e.what()));
    *reply.mutable_error() = bus::make_error(v1::Error::INTERNAL, printable(e.what()));
  }
  return reply;
}

v1::SubmitJobReply RequestHandler::submit_job(const v1::SubmitJob& submit,
                                              const std::string& request_id,
                                              const std::string& client) {
  if (request_id.empty()) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, "a SubmitJob needs a request_id", "request_id");
  }
  storage::JobStore reads(reader_);

  v1::SubmitJobReply reply;

  storage::NewJob job;
  job.request_id = request_id;
  job.client = client;
  job.name = submit.name().empty() ? submit.scene().name() : submit.name();
  job.priority = submit.priority();
  check_text(job.name, kMaxNameLength, "name");
  if (static_cast<std::size_t>(submit.tags_size()) > kMaxTags) {
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  "at most " + std::to_string(kMaxTags) + " tags per job", "tags");
  }
  for (const auto& tag : submit.tags()) {
    if (tag.empty()) throw Refusal(v1::Error::INVALID_ARGUMENT, "a tag is empty", "tags");
    check_text(tag, kMaxTagLength, "tags");
    job.tags.push_back(tag);
  }

  // A resend is answered with the job the first one created, whatever the limits say now.
  // (This thread is the only one inserting jobs, so the reader has seen every insert.)
  if (const auto existing = reads.job_for_request(request_id)) {
    *reply.mutable_job() = require_job(*existing);
    reply.set_duplicate(true);
    return reply;
  }

  // The model is fixed now, so that the worker (and a resume) runs the configuration checked here.
  const ActiveModel model = models_.active();
  const AdmittedScene admitted = admit_scene(submit.scene(), model, config_);
  const std::uint32_t queued = reads.count_jobs(client, v1::JOB_STATE_QUEUED);
  if (queued >= config_.max_queued_per_client) {
    throw Refusal(v1::Error::LIMIT_EXCEEDED,
                  client + " already has " + std::to_string(queued) +
                      " queued jobs, the limit max_queued_per_client",
                  "max_queued_per_client");
  }

  job.scene_json = scene::scene_to_json(submit.scene());
  job.particles = admitted.particles;
  job.target_strain = admitted.target_strain;
  job.scene_key = admitted.scene_key;
  if (submit.scene().has_accuracy()) {
    job.accuracy_model_id = model.id;
    job.accuracy_model = model.label;
    if (model.calibration)
      job.cost_calibration_json = accuracy::calibration_to_json(*model.calibration);
  }
  const storage::InsertedJob inserted =
      writer_.run([&](storage::Database& db) { return storage::JobStore(db).insert_job(job); });
  if (!inserted.duplicate) {
    scheduler_.enqueue(inserted.job_id, job.priority);
    spdlog::info(
        "job {} submitted by {}: '{}' ({} grains, strain {}, priority {}{})", inserted.job_id,
        client, job.name, job.particles, job.target_strain, job.priority,
        submit.scene().has_accuracy() ? ", accuracy target resolved with the " + model.label : "");
  }
  *reply.mutable_job() = require_job(inserted.job_id);
  reply.set_duplicate(inserted.duplicate);
  return reply;
}

v1::Job RequestHandler::require_job(std::uint64_t job_id) {
  check_row_id(job_id, "job", "job_id");
  auto job = storage::JobStore(reader_).find_job(job_id);
  if (!job) {
    throw Refusal(v1::Error::NOT_FOUND, "no job " + std::to_string(job_id), "job_id");
  }
  return *std::move(job);
}

v1::GetJobReply RequestHandler::get_job(const v1::GetJob& get) {
  v1::GetJobReply reply;
  *reply.mutable_job() = require_job(get.job_id());
  if (get.include_scene()) {
    const auto json = storage::JobStore(reader_).scene_json(get.job_id());
    if (json)
      *reply.mutable_job()->mutable_scene() = scene::parse_scene_json(*json, "stored scene");
  }
  return reply;
}

v1::ListJobsReply RequestHandler::list_jobs(const v1::ListJobs& list) {
  storage::JobFilter filter;
  for (const int state : list.states()) {
    const auto typed = static_cast<v1::JobState>(state);
    if (!v1::JobState_IsValid(state) || typed == v1::JOB_STATE_UNSPECIFIED) {
      throw Refusal(v1::Error::INVALID_ARGUMENT, "unknown job state " + std::to_string(state),
                    "states");
    }
    filter.states.push_back(typed);
  }
  filter.tag = list.tag();
  filter.client = list.client();
  filter.submitted_after_unix_ms = list.submitted_after_unix_ms();
  filter.submitted_before_unix_ms = list.submitted_before_unix_ms();
  filter.limit = list.limit() == 0 ? kDefaultListLimit : std::min(list.limit(), kMaxListLimit);
  v1::ListJobsReply reply;
  for (auto& job : storage::JobStore(reader_).list_jobs(filter)) {
    *reply.add_jobs() = std::move(job);
  }
  return reply;
}

v1::CancelJobReply RequestHandler::cancel_job(const v1::CancelJob& cancel, const Caller& caller) {
  const v1::Job job = require_job(cancel.job_id());
  require_owner(caller, job.client(), "job " + std::to_string(job.id()));
  v1::CancelJobReply reply;
  request_cancel(scheduler_, writer_, job.id());
  *reply.mutable_job() = require_job(job.id());
  return reply;
}

v1::SetJobPriorityReply RequestHandler::set_job_priority(const v1::SetJobPriority& set,
                                                         const Caller& caller) {
  const v1::Job job = require_job(set.job_id());
  const std::string what = "job " + std::to_string(job.id());
  require_owner(caller, job.client(), what);
  const bool stored = writer_.run([&](storage::Database& db) {
    return storage::JobStore(db).set_priority(job.id(), set.priority());
  });
  if (!stored) {
    throw Refusal(v1::Error::INVALID_ARGUMENT,
                  what + " is " + bus::job_state_name(job.state()) +
                      ": only a queued job changes its place in the queue",
                  "job_id");
  }
  scheduler_.reprioritize(job.id(), set.priority());  // a worker may have just taken it: fine
  spdlog::info("{}: priority {} (was {}), set by {}", what, set.priority(), job.priority(),
               caller.name);
  v1::SetJobPriorityReply reply;
  *reply.mutable_job() = require_job(job.id());
  return reply;
}

v1::GetResultReply RequestHandler::get_result(const v1::GetResult& get) {
  v1::GetResultReply reply;
  *reply.mutable_job() = require_job(get.job_id());
  storage::JobStore reads(reader_);
  auto summary = reads.result_summary(get.job_id());
  if (!summary) {
    const v1::Job& job = reply.job();
    std::string message = "job " + std::to_string(job.id());
    if (storage::is_final_state(job.state())) {
      message += " " + bus::job_state_name(job.state());
      if (!job.message().empty()) message += " (" + job.message() + ")";
      message += ": it has no result";
    } else {
      message += " is " + bus::job_state_name(job.state());
      if (job.state() == v1::JOB_STATE_RUNNING) {
        message += " (" + std::to_string(std::lround(100 * job.progress_fraction())) + " %)";
      }
      message += ": no result yet";
    }
    throw Refusal(v1::Error::NOT_READY, message, "job_id");
  }
  *reply.mutable_summary() = *std::move(summary);
  if (get.include_series()) {
    storage::SeriesPage page = reads.series(get.job_id(), get.max_points());
    reply.set_series_total_points(page.total_points);
    for (auto& point : page.points) *reply.add_series() = std::move(point);
  }
  return reply;
}

bool RequestHandler::handle_run_request(const v1::Request& request, const Caller& caller,
                                        v1::Reply& reply) {
  if (runs_ == nullptr) return false;
  switch (request.body_case()) {
    case v1::Request::kOpenRun:
      *reply.mutable_open_run() =
          runs_->open_run(request.open_run(), request.request_id(), caller.name);
      return true;
    case v1::Request::kAppendSamples:
      *reply.mutable_ack() = runs_->append(request.append_samples(), caller);
      return true;
    case v1::Request::kFinishRun:
      *reply.mutable_finish_run() = runs_->finish_run(request.finish_run(), caller);
      return true;
    case v1::Request::kListRuns:
      *reply.mutable_list_runs() = runs_->list_runs(request.list_runs());
      return true;
    case v1::Request::kGetRunSteady:
      *reply.mutable_get_run_steady() = runs_->get_run_steady(request.get_run_steady());
      return true;
    case v1::Request::kGetRunSeries:
      *reply.mutable_get_run_series() = runs_->get_run_series(request.get_run_series());
      return true;
    default:
      return false;
  }
}

v1::Pong RequestHandler::ping(const Caller& caller) {
  v1::Pong pong;
  pong.set_caller(caller.name);
  pong.set_caller_role(caller.role);
  pong.set_curve(curve_);
  pong.set_version(MENISCUS_VERSION);
  pong.set_workers(static_cast<std::uint32_t>(config_.workers));
  pong.set_queued_jobs(static_cast<std::uint32_t>(scheduler_.queued_count()));
  pong.set_running_jobs(static_cast<std::uint32_t>(scheduler_.running_count()));
  return pong;
}

}  // namespace meniscus::daemon
