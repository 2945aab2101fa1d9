#pragma once
// What each request does: validation, limits, storage, scheduling. Socket-free, so that the rules
// read in one place; api_server.cpp moves the frames.
#include <mutex>
#include <string>
#include <string_view>

#include "access_rules.hpp"
#include "accuracy_models.hpp"
#include "campaign_requests.hpp"
#include "daemon_config.hpp"
#include "key_requests.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/bus.pb.h"
#include "run_ingest.hpp"
#include "scheduler.hpp"
#include "tomography_requests.hpp"
#include "twin_queries.hpp"

namespace meniscus::daemon {

class RequestHandler {
 public:
  // Reads go through a connection of the handler's own; writes through `writer`.
  // `runs` serves the acquisition requests; without it they get UNKNOWN_BODY.
  RequestHandler(const DaemonConfig& config, storage::Writer& writer, Scheduler& scheduler,
                 RunIngest* runs = nullptr);

  // Never throws: every failure becomes an Error reply. `peer` says who asks (access_rules.hpp):
  // its key with CURVE, else the request's client or the peer's address. Thread-safe: one
  // request at a time (the api thread and the dashboard's HTTP threads share the handler);
  // re-entrant, as the comparator submits from inside a request.
  v1::Reply handle(const v1::Request& request, const Peer& peer);
  // Whether this daemon authenticates with CURVE (Ping says so).
  void set_curve(bool on) { curve_ = on; }

  // The twin's queries (ListComparisons, ListSteadyStates); not owned. Set before the api starts.
  void set_twin_queries(TwinQueries* twin) { twin_ = twin; }
  // The campaign requests; not owned. Set before the api starts.
  void set_campaign_requests(CampaignRequests* campaigns) { campaigns_ = campaigns; }
  // The calibration that prices quotes and accuracy targets; not owned. Set before the api starts.
  void set_calibration(const MachineCalibration* calibration) {
    models_.set_calibration(calibration);
  }

 private:
  v1::SubmitJobReply submit_job(const v1::SubmitJob& submit, const std::string& request_id,
                                const std::string& client);
  v1::GetJobReply get_job(const v1::GetJob& get);
  v1::ListJobsReply list_jobs(const v1::ListJobs& list);
  v1::CancelJobReply cancel_job(const v1::CancelJob& cancel, const Caller& caller);
  v1::SetJobPriorityReply set_job_priority(const v1::SetJobPriority& set, const Caller& caller);
  v1::GetResultReply get_result(const v1::GetResult& get);
  v1::Pong ping(const Caller& caller);
  // The acquisition requests (OpenRun ... GetRunSeries), or false when the body is not one.
  bool handle_run_request(const v1::Request& request, const Caller& caller, v1::Reply& reply);

  v1::Job require_job(std::uint64_t job_id);

  const DaemonConfig& config_;
  storage::Writer& writer_;
  Scheduler& scheduler_;
  RunIngest* runs_;
  TwinQueries* twin_ = nullptr;
  CampaignRequests* campaigns_ = nullptr;
  storage::Database reader_;
  AccuracyModels models_;  // PutAccuracyModel, ListAccuracyModels, QuoteScene; submit's model
  KeyRequests keys_;
  TomographyRequests tomographies_;
  bool curve_ = false;
  std::recursive_mutex serial_;
};

}  // namespace meniscus::daemon
