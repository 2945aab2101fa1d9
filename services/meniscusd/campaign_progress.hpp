#pragma once
// A campaign's state as its cells' jobs give it (core/campaign's campaign_status), read for
// GetCampaign and ListCampaigns, and published as campaign/<id>/progress whenever one of its jobs
// ends. Called from the api thread and from the executors' threads: one read connection of its
// own, behind a lock.
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "daemon_config.hpp"
#include "event_publisher.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/v1/campaign.pb.h"

namespace meniscus::daemon {

class CampaignProgress {
 public:
  // `events` may be null (no events are published).
  CampaignProgress(const DaemonConfig& config, EventPublisher* events);

  std::optional<v1::CampaignStatus> status(std::uint64_t campaign_id);  // with its cells
  std::vector<v1::CampaignStatus> list(std::uint32_t limit);            // newest first, no cells

  void publish(std::uint64_t campaign_id);
  // A job ended (or was cancelled): publishes every campaign that follows it.
  void job_ended(std::uint64_t job_id);

 private:
  std::optional<v1::CampaignStatus> status_locked(std::uint64_t campaign_id);
  // CPUs the executor runs a campaign's jobs on at once, for the ETA.
  double parallel_cpus(std::uint32_t running_jobs) const;

  const DaemonConfig& config_;
  EventPublisher* events_;
  std::mutex mutex_;
  storage::Database reader_;
};

}  // namespace meniscus::daemon
