// Campaigns in the database: a campaign, its new jobs and its cells are stored as one; a resent
// submission stores nothing; cells sharing an earlier cell's scene or reusing an older job point
// at that job; a job's campaigns are found from it; jobs remember their scene's reuse key.
#include "meniscus/storage/campaign_store.hpp"

#include <gtest/gtest.h>

#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

NewJob job_with_key(const std::string& request_id, const std::string& key) {
  NewJob job;
  job.request_id = request_id;
  job.client = "tester";
  job.name = request_id;
  job.scene_json = "{}";
  job.scene_key = key;
  return job;
}

NewCampaignCell cell(std::uint32_t index, std::string key,
                     std::variant<NewJob, SameAsCell, ExistingJob> job) {
  NewCampaignCell c;
  c.index = index;
  (*c.grid.mutable_fields())["inertial_number"].set_number_value(0.01 * (index + 1));
  c.scene_key = std::move(key);
  c.predicted_cpu_s = 10.0 * (index + 1);
  c.job = std::move(job);
  return c;
}

TEST(CampaignStore, StoresACampaignWithItsJobsOnceAndFindsItFromItsJobs) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  JobStore jobs(db);
  const std::uint64_t older = jobs.insert_job(job_with_key("older", "key-c")).job_id;
  ASSERT_EQ(jobs.reusable_job("key-c"), older);  // queued: its result will come
  EXPECT_FALSE(jobs.reusable_job("key-a").has_value());

  NewCampaign campaign;
  campaign.request_id = "campaign-1";
  campaign.name = "grid";
  campaign.client = "tester";
  campaign.calibration = "host (cpu)";
  campaign.cells.push_back(cell(1, "key-b", job_with_key("campaign-1/cell/1", "key-b")));
  campaign.cells.push_back(cell(0, "key-a", job_with_key("campaign-1/cell/0", "key-a")));
  campaign.cells.push_back(cell(2, "key-c", ExistingJob{older}));
  campaign.cells.push_back(cell(3, "key-a", SameAsCell{0}));
  CampaignStore store(db);
  const InsertedCampaign inserted = store.insert_campaign(campaign);
  EXPECT_FALSE(inserted.duplicate);
  ASSERT_EQ(inserted.created_jobs.size(), 2u);
  EXPECT_LT(inserted.created_jobs[0], inserted.created_jobs[1]);  // in the cells' order

  const auto cells = store.cells(inserted.campaign_id);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[0].index, 0u);  // grid order
  EXPECT_EQ(cells[0].job_id, inserted.created_jobs[1]);
  EXPECT_EQ(cells[0].origin, JobOrigin::kCreated);
  EXPECT_DOUBLE_EQ(cells[0].grid.fields().at("inertial_number").number_value(), 0.01);
  EXPECT_EQ(cells[2].job_id, older);
  EXPECT_EQ(cells[2].origin, JobOrigin::kReused);
  EXPECT_EQ(cells[3].job_id, cells[0].job_id);
  EXPECT_EQ(cells[3].origin, JobOrigin::kShared);
  EXPECT_DOUBLE_EQ(cells[3].predicted_cpu_s, 40.0);

  const auto found = store.find_campaign(inserted.campaign_id);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->name, "grid");
  EXPECT_EQ(found->calibration, "host (cpu)");
  EXPECT_EQ(store.campaigns_of_job(older), std::vector<std::uint64_t>{inserted.campaign_id});
  EXPECT_EQ(jobs.reusable_job("key-a"), inserted.created_jobs[1]);

  // A resend changes nothing.
  const InsertedCampaign again = store.insert_campaign(campaign);
  EXPECT_TRUE(again.duplicate);
  EXPECT_EQ(again.campaign_id, inserted.campaign_id);
  EXPECT_TRUE(again.created_jobs.empty());
  EXPECT_EQ(store.list_campaigns(10).size(), 1u);

  // A failed job is not reused; a done one is preferred to a queued one.
  jobs.finish_job(older, v1::JOB_STATE_FAILED, "numerical failure");
  EXPECT_FALSE(jobs.reusable_job("key-c").has_value());
}

TEST(CampaignStore, ACellSharingALaterCellsJobIsRefusedAndNothingIsStored) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  NewCampaign campaign;
  campaign.request_id = "campaign-2";
  campaign.client = "tester";
  campaign.cells.push_back(cell(0, "key-a", SameAsCell{1}));
  CampaignStore store(db);
  EXPECT_THROW(store.insert_campaign(campaign), StorageError);
  EXPECT_TRUE(store.list_campaigns(10).empty());
}

}  // namespace
}  // namespace meniscus::storage
