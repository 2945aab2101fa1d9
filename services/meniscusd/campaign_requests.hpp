#pragma once
// The campaign requests: SubmitCampaign (every cell admitted like a job, priced with the active
// model, stored results of the same resolved scene reused, the rest queued cheapest first, all
// stored in one transaction), GetCampaign, ListCampaigns, CancelCampaign. Served on the api
// thread with a read connection of its own; writes go through the writer.
#include <cstdint>
#include <string>

#include "access_rules.hpp"
#include "accuracy_models.hpp"
#include "campaign_progress.hpp"
#include "daemon_config.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/bus.pb.h"
#include "scheduler.hpp"

namespace meniscus::daemon {

class CampaignRequests {
 public:
  // `calibration` prices the cells (not owned; null: the shipped coefficients).
  CampaignRequests(const DaemonConfig& config, storage::Writer& writer, Scheduler& scheduler,
                   CampaignProgress& progress, const MachineCalibration* calibration);

  // False when the request is not a campaign request. Throws Refusal for a bad one.
  bool handle(const v1::Request& request, const Caller& caller, v1::Reply& reply);

 private:
  v1::SubmitCampaignReply submit(const v1::SubmitCampaign& submit, const std::string& request_id,
                                 const std::string& client);
  // Only the campaign's owner (or an admin) may cancel it.
  v1::CampaignStatus cancel(std::uint64_t campaign_id, const Caller& caller);
  v1::CampaignStatus require(std::uint64_t campaign_id);

  const DaemonConfig& config_;
  storage::Writer& writer_;
  Scheduler& scheduler_;
  CampaignProgress& progress_;
  AccuracyModels models_;
  storage::Database reader_;
};

}  // namespace meniscus::daemon
