#include "meniscus/storage/campaign_store.hpp"

#include <sqlite3.h>

#include <array>
#include <map>

#include "stored_json.hpp"

namespace meniscus::storage {
namespace {

constexpr std::string_view kCampaignColumns =
    "campaign_id, name, client, calibration, submitted_unix_ms";

StoredCampaign read_campaign(const Statement& row) {
  StoredCampaign campaign;
  campaign.campaign_id = static_cast<std::uint64_t>(row.column_int(0));
  campaign.name = row.column_text(1);
  campaign.client = row.column_text(2);
  campaign.calibration = row.column_text(3);
  campaign.submitted_unix_ms = row.column_int(4);
  return campaign;
}

// In the enum's order; the stored text, so never renamed.
constexpr std::array<std::string_view, 3> kJobOriginNames = {"created", "shared", "reused"};

JobOrigin job_origin_from_text(const std::string& text) {
  for (std::size_t i = 0; i < kJobOriginNames.size(); ++i)
    if (kJobOriginNames[i] == text) return static_cast<JobOrigin>(i);
  throw StorageError(SQLITE_CORRUPT, "campaign_cells.job_origin '" + text + "' is not known");
}

}  // namespace

std::string_view job_origin_text(JobOrigin origin) {
  return kJobOriginNames.at(static_cast<std::size_t>(origin));
}

InsertedCampaign CampaignStore::insert_campaign(const NewCampaign& campaign) {
  Transaction transaction(db_);
  if (const auto existing = campaign_for_request(campaign.request_id)) return {*existing, true, {}};
  db_.prepare(
         "INSERT INTO campaigns (request_id, name, client, campaign_json, calibration, "
         "submitted_unix_ms) VALUES (?, ?, ?, ?, ?, ?)")
      .bind_all(campaign.request_id, campaign.name, campaign.client, campaign.campaign_json,
                campaign.calibration, now_unix_ms())
      .run();
  InsertedCampaign inserted;
  inserted.campaign_id = static_cast<std::uint64_t>(db_.last_insert_rowid());

  JobStore jobs(db_);
  std::map<std::uint32_t, std::uint64_t> job_of_cell;
  Statement insert_cell = db_.prepare(
      "INSERT INTO campaign_cells (campaign_id, cell_index, grid_json, scene_key, "
      "predicted_cpu_s, job_id, job_origin) VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const NewCampaignCell& cell : campaign.cells) {
    std::uint64_t job_id = 0;
    JobOrigin origin = JobOrigin::kCreated;
    if (const auto* job = std::get_if<NewJob>(&cell.job)) {
      job_id = jobs.insert_job_in_transaction(*job).job_id;
      inserted.created_jobs.push_back(job_id);
    } else if (const auto* same = std::get_if<SameAsCell>(&cell.job)) {
      const auto it = job_of_cell.find(same->cell_index);
      if (it == job_of_cell.end())
        throw StorageError(SQLITE_MISUSE, "campaign cell " + std::to_string(cell.index) +
                                              " shares the job of a later or unknown cell");
      job_id = it->second;
      origin = JobOrigin::kShared;
    } else {
      job_id = std::get<ExistingJob>(cell.job).job_id;
      origin = JobOrigin::kReused;
    }
    job_of_cell[cell.index] = job_id;
    insert_cell.reset();
    insert_cell
        .bind_all(inserted.campaign_id, cell.index, proto::to_json(cell.grid), cell.scene_key,
                  cell.predicted_cpu_s, job_id, job_origin_text(origin))
        .run();
  }
  transaction.commit();
  return inserted;
}

std::optional<std::uint64_t> CampaignStore::campaign_for_request(std::string_view request_id) {
  Statement statement = db_.prepare("SELECT campaign_id FROM campaigns WHERE request_id = ?");
  statement.bind(1, request_id);
  if (!statement.step()) return std::nullopt;
  return static_cast<std::uint64_t>(statement.column_int(0));
}

std::optional<StoredCampaign> CampaignStore::find_campaign(std::uint64_t campaign_id) {
  Statement statement = db_.prepare("SELECT " + std::string(kCampaignColumns) +
                                    " FROM campaigns WHERE campaign_id = ?");
  statement.bind(1, campaign_id);
  if (!statement.step()) return std::nullopt;
  return read_campaign(statement);
}

std::vector<StoredCampaign> CampaignStore::list_campaigns(std::uint32_t limit) {
  Statement statement = db_.prepare("SELECT " + std::string(kCampaignColumns) +
                                    " FROM campaigns ORDER BY campaign_id DESC LIMIT ?");
  statement.bind(1, limit);
  std::vector<StoredCampaign> campaigns;
  while (statement.step()) campaigns.push_back(read_campaign(statement));
  return campaigns;
}

std::vector<StoredCampaignCell> CampaignStore::cells(std::uint64_t campaign_id) {
  Statement statement = db_.prepare(
      "SELECT cell_index, grid_json, scene_key, predicted_cpu_s, job_id, job_origin "
      "FROM campaign_cells WHERE campaign_id = ? ORDER BY cell_index");
  statement.bind(1, campaign_id);
  std::vector<StoredCampaignCell> cells;
  while (statement.step()) {
    StoredCampaignCell cell;
    cell.index = static_cast<std::uint32_t>(statement.column_int(0));
    cell.grid = stored_message<google::protobuf::Struct>(statement.column_text(1),
                                                         "campaign_cells.grid_json");
    cell.scene_key = statement.column_text(2);
    cell.predicted_cpu_s = statement.column_double(3);
    cell.job_id = static_cast<std::uint64_t>(statement.column_int(4));
    cell.origin = job_origin_from_text(statement.column_text(5));
    cells.push_back(std::move(cell));
  }
  return cells;
}

std::vector<std::uint64_t> CampaignStore::campaigns_of_job(std::uint64_t job_id) {
  Statement statement = db_.prepare(
      "SELECT DISTINCT campaign_id FROM campaign_cells WHERE job_id = ? ORDER BY campaign_id");
  statement.bind(1, job_id);
  std::vector<std::uint64_t> campaigns;
  while (statement.step()) campaigns.push_back(static_cast<std::uint64_t>(statement.column_int(0)));
  return campaigns;
}

}  // namespace meniscus::storage
