#pragma once
// Typed access to the campaign tables: campaigns and campaign_cells. A cell follows one job; the
// job's state and result are the cell's (read through JobStore), so nothing is stored twice.
// Writes belong on the writer thread (writer.hpp), reads on any connection of their own.
#include <google/protobuf/struct.pb.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/storage/job_store.hpp"

namespace meniscus::storage {

// How a cell got its job (campaign_cells.job_origin).
enum class JobOrigin { kCreated, kShared, kReused };
std::string_view job_origin_text(JobOrigin origin);

struct SameAsCell {
  std::uint32_t cell_index = 0;  // an earlier cell of this campaign
};
struct ExistingJob {
  std::uint64_t job_id = 0;  // a job that existed before the campaign
};

struct NewCampaignCell {
  std::uint32_t index = 0;
  google::protobuf::Struct grid;  // the cell's axis values
  std::string scene_key;
  double predicted_cpu_s = 0;
  std::variant<NewJob, SameAsCell, ExistingJob> job;
};

struct NewCampaign {
  std::string request_id;
  std::string name;
  std::string client;
  std::string campaign_json;
  std::string calibration;
  std::vector<NewCampaignCell> cells;  // jobs are inserted in this order
};

struct InsertedCampaign {
  std::uint64_t campaign_id = 0;
  bool duplicate = false;                   // the request_id had already created it
  std::vector<std::uint64_t> created_jobs;  // in insertion order; empty for a duplicate
};

struct StoredCampaign {
  std::uint64_t campaign_id = 0;
  std::string name;
  std::string client;
  std::string calibration;
  std::int64_t submitted_unix_ms = 0;
};

struct StoredCampaignCell {
  std::uint32_t index = 0;
  google::protobuf::Struct grid;
  std::string scene_key;
  double predicted_cpu_s = 0;
  std::uint64_t job_id = 0;
  JobOrigin origin = JobOrigin::kCreated;
};

class CampaignStore {
 public:
  explicit CampaignStore(Database& db) : db_(db) {}

  // The campaign, its new jobs and its cells in one transaction. Idempotent on request_id: a
  // second insert with the same request_id changes nothing and returns the first campaign.
  InsertedCampaign insert_campaign(const NewCampaign& campaign);

  std::optional<std::uint64_t> campaign_for_request(std::string_view request_id);
  std::optional<StoredCampaign> find_campaign(std::uint64_t campaign_id);
  std::vector<StoredCampaign> list_campaigns(std::uint32_t limit);   // newest first
  std::vector<StoredCampaignCell> cells(std::uint64_t campaign_id);  // grid order
  // The campaigns one of whose cells follows this job.
  std::vector<std::uint64_t> campaigns_of_job(std::uint64_t job_id);

 private:
  Database& db_;
};

}  // namespace meniscus::storage
