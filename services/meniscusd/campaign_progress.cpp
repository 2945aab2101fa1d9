#include "campaign_progress.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "meniscus/campaign/campaign_status.hpp"
#include "meniscus/storage/campaign_store.hpp"
#include "meniscus/storage/job_store.hpp"

namespace meniscus::daemon {

CampaignProgress::CampaignProgress(const DaemonConfig& config, EventPublisher* events)
    : config_(config), events_(events), reader_(storage::Database::open(config.db_path)) {}

double CampaignProgress::parallel_cpus(std::uint32_t running_jobs) const {
  if (config_.executor == "slurm")
    return std::max<double>(running_jobs, 1) * std::max(config_.slurm.cpus_per_job, 1);
  return static_cast<double>(std::max(config_.workers, 1)) * std::max(config_.threads_per_job, 1);
}

std::optional<v1::CampaignStatus> CampaignProgress::status_locked(std::uint64_t campaign_id) {
  storage::CampaignStore campaigns(reader_);
  const auto stored = campaigns.find_campaign(campaign_id);
  if (!stored) return std::nullopt;
  v1::CampaignStatus header;
  header.set_id(stored->campaign_id);
  header.set_name(stored->name);
  header.set_client(stored->client);
  header.set_submitted_unix_ms(stored->submitted_unix_ms);
  header.set_calibration(stored->calibration);

  storage::JobStore jobs(reader_);
  std::vector<campaign::CellRecord> records;
  std::uint32_t running = 0;
  for (const storage::StoredCampaignCell& stored_cell : campaigns.cells(campaign_id)) {
    campaign::CellRecord record;
    v1::CampaignCell& cell = record.cell;
    cell.set_index(stored_cell.index);
    *cell.mutable_grid() = stored_cell.grid;
    cell.set_scene_key(stored_cell.scene_key);
    cell.set_predicted_cpu_s(stored_cell.predicted_cpu_s);
    cell.set_job(stored_cell.job_id);
    cell.set_reused(stored_cell.origin == storage::JobOrigin::kReused);
    record.runs_own_job = stored_cell.origin == storage::JobOrigin::kCreated;
    if (auto job = jobs.find_job(stored_cell.job_id)) record.job = *std::move(job);
    if (record.job.state() == v1::JOB_STATE_DONE)
      record.summary = jobs.result_summary(stored_cell.job_id);
    if (record.runs_own_job && record.job.state() == v1::JOB_STATE_RUNNING) ++running;
    records.push_back(std::move(record));
  }
  return campaign::campaign_status(std::move(header), std::move(records), parallel_cpus(running));
}

std::optional<v1::CampaignStatus> CampaignProgress::status(std::uint64_t campaign_id) {
  const std::lock_guard lock(mutex_);
  return status_locked(campaign_id);
}

std::vector<v1::CampaignStatus> CampaignProgress::list(std::uint32_t limit) {
  const std::lock_guard lock(mutex_);
  std::vector<v1::CampaignStatus> statuses;
  for (const auto& stored : storage::CampaignStore(reader_).list_campaigns(limit))
    if (auto status = status_locked(stored.campaign_id))
      statuses.push_back(campaign::without_cells(*std::move(status)));
  return statuses;
}

void CampaignProgress::publish(std::uint64_t campaign_id) {
  if (events_ == nullptr) return;
  auto current = status(campaign_id);
  if (!current) return;
  v1::Event event;
  *event.mutable_campaign_progress() = campaign::without_cells(*std::move(current));
  events_->publish("campaign/" + std::to_string(campaign_id) + "/progress", std::move(event));
}

void CampaignProgress::job_ended(std::uint64_t job_id) {
  std::vector<std::uint64_t> campaigns;
  try {
    const std::lock_guard lock(mutex_);
    campaigns = storage::CampaignStore(reader_).campaigns_of_job(job_id);
  } catch (const std::exception& e) {
    spdlog::warn("job {}: its campaigns' progress is not published: {}", job_id, e.what());
    return;
  }
  for (const std::uint64_t campaign_id : campaigns) publish(campaign_id);
}

}  // namespace meniscus::daemon
