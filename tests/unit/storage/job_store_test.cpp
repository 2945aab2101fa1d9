// Jobs, their results and series through the typed store.
#include "meniscus/storage/job_store.hpp"

#include <gtest/gtest.h>

#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

NewJob make_job(const std::string& request_id, const std::string& client = "alice",
                int priority = 0) {
  NewJob job;
  job.request_id = request_id;
  job.client = client;
  job.name = "job " + request_id;
  job.tags = {"dry", "quick"};
  job.priority = priority;
  job.scene_json = R"({"name": "x"})";
  job.particles = 500;
  job.target_strain = 3;
  return job;
}

class JobStoreTest : public ::testing::Test {
 protected:
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  JobStore store{db};
};

TEST_F(JobStoreTest, ANewJobIsQueuedWithItsTags) {
  const InsertedJob inserted = store.insert_job(make_job("r1"));
  EXPECT_FALSE(inserted.duplicate);
  const auto job = store.find_job(inserted.job_id);
  ASSERT_TRUE(job);
  EXPECT_EQ(job->state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(job->name(), "job r1");
  EXPECT_EQ(job->client(), "alice");
  EXPECT_EQ(job->particles(), 500u);
  EXPECT_EQ(job->target_strain(), 3);
  ASSERT_EQ(job->tags_size(), 2);
  EXPECT_EQ(job->tags(0), "dry");
  EXPECT_GT(job->submitted_unix_ms(), 0);
  EXPECT_EQ(job->started_unix_ms(), 0);
  EXPECT_EQ(store.scene_json(inserted.job_id), R"({"name": "x"})");
}

TEST_F(JobStoreTest, ResubmittingTheSameRequestReturnsTheSameJob) {
  const InsertedJob first = store.insert_job(make_job("r1"));
  const InsertedJob again = store.insert_job(make_job("r1"));
  EXPECT_TRUE(again.duplicate);
  EXPECT_EQ(again.job_id, first.job_id);
  EXPECT_EQ(store.list_jobs({}).size(), 1u);
}

TEST_F(JobStoreTest, ListFiltersByStateTagClientAndTime) {
  const auto a = store.insert_job(make_job("a", "alice")).job_id;
  auto tagged = make_job("b", "bob");
  tagged.tags = {"wet"};
  const auto b = store.insert_job(tagged).job_id;
  ASSERT_TRUE(store.mark_running(b));

  JobFilter running;
  running.states = {v1::JOB_STATE_RUNNING};
  ASSERT_EQ(store.list_jobs(running).size(), 1u);
  EXPECT_EQ(store.list_jobs(running)[0].id(), b);

  JobFilter wet;
  wet.tag = "wet";
  ASSERT_EQ(store.list_jobs(wet).size(), 1u);
  EXPECT_EQ(store.list_jobs(wet)[0].id(), b);

  JobFilter alice;
  alice.client = "alice";
  ASSERT_EQ(store.list_jobs(alice).size(), 1u);
  EXPECT_EQ(store.list_jobs(alice)[0].id(), a);

  JobFilter future;
  future.submitted_after_unix_ms = now_unix_ms() + 60'000;
  EXPECT_TRUE(store.list_jobs(future).empty());

  const auto all = store.list_jobs({});
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id(), b);  // newest first
}

TEST_F(JobStoreTest, UnfinishedJobsComeInterruptedFirstThenByPriorityThenFifo) {
  const auto low = store.insert_job(make_job("low", "c", 0)).job_id;
  const auto high = store.insert_job(make_job("high", "c", 5)).job_id;
  const auto low_later = store.insert_job(make_job("low2", "c", 0)).job_id;
  const auto interrupted = store.insert_job(make_job("run", "c", -3)).job_id;
  const auto finished = store.insert_job(make_job("fin", "c", 9)).job_id;
  ASSERT_TRUE(store.mark_running(interrupted));
  ASSERT_TRUE(store.finish_job(finished, v1::JOB_STATE_CANCELLED, "by user"));

  const auto jobs = store.unfinished_jobs();
  ASSERT_EQ(jobs.size(), 4u);
  EXPECT_EQ(jobs[0].job_id, interrupted);
  EXPECT_EQ(jobs[0].state, v1::JOB_STATE_RUNNING);
  EXPECT_EQ(jobs[1].job_id, high);
  EXPECT_EQ(jobs[2].job_id, low);
  EXPECT_EQ(jobs[3].job_id, low_later);
}

TEST_F(JobStoreTest, CheckpointsAreKeptWhileRunningAndDroppedWhenFinished) {
  const auto id = store.insert_job(make_job("r")).job_id;
  store.save_checkpoint(id, "ignored while queued", 0.1);
  EXPECT_FALSE(store.checkpoint(id));
  ASSERT_TRUE(store.mark_running(id));
  const std::string state("\x01\x00\x02", 3);
  store.save_checkpoint(id, state, 1.5);
  EXPECT_EQ(store.checkpoint(id), state);
  EXPECT_EQ(store.find_job(id)->checkpoint_strain(), 1.5);
  ASSERT_TRUE(store.finish_job(id, v1::JOB_STATE_FAILED, "diverged"));
  EXPECT_FALSE(store.checkpoint(id));
  EXPECT_EQ(store.find_job(id)->message(), "diverged");
}

TEST_F(JobStoreTest, AFinalStateIsNotOverwritten) {
  const auto id = store.insert_job(make_job("r")).job_id;
  ASSERT_TRUE(store.finish_job(id, v1::JOB_STATE_CANCELLED, "by user"));
  EXPECT_FALSE(store.finish_job(id, v1::JOB_STATE_FAILED, "late"));
  EXPECT_FALSE(store.mark_running(id));
  EXPECT_EQ(store.find_job(id)->state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(store.count_jobs("alice", v1::JOB_STATE_QUEUED), 0u);
}

TEST_F(JobStoreTest, AStoredResultRoundTripsAndMarksTheJobDone) {
  const auto id = store.insert_job(make_job("r")).job_id;
  ASSERT_TRUE(store.mark_running(id));
  v1::Summary summary;
  summary.set_status("ok");
  summary.set_mu_eff(0.31);
  summary.set_strain(3);
  summary.add_effects("capillary");
  std::vector<v1::SeriesPoint> series(11);
  for (std::uint32_t i = 0; i < series.size(); ++i) {
    series[i].set_seq(i);
    series[i].set_strain(0.3 * i);
  }
  store.store_result(id, summary, series);

  const auto stored = store.result_summary(id);
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->SerializeAsString(), summary.SerializeAsString());
  EXPECT_FALSE(stored->has_reduced_pressure());  // dry: stays null
  const auto job = store.find_job(id);
  EXPECT_EQ(job->state(), v1::JOB_STATE_DONE);
  EXPECT_EQ(job->progress_fraction(), 1);

  EXPECT_EQ(store.series(id).points.size(), 11u);
  const SeriesPage thinned = store.series(id, 4);
  EXPECT_EQ(thinned.total_points, 11u);
  ASSERT_EQ(thinned.points.size(), 4u);
  EXPECT_EQ(thinned.points.front().seq(), 0u);
  EXPECT_EQ(thinned.points.back().seq(), 10u);
}

TEST_F(JobStoreTest, StoringTheSameSeriesTwiceKeepsOneRowPerSeq) {
  const auto id = store.insert_job(make_job("r")).job_id;
  std::vector<v1::SeriesPoint> series(3);
  for (std::uint32_t i = 0; i < series.size(); ++i) series[i].set_seq(i);
  v1::Summary summary;
  store.store_result(id, summary, series);
  store.store_result(id, summary, series);
  EXPECT_EQ(store.series(id).total_points, 3u);
}

TEST(JobState, TextRoundTrips) {
  for (const auto state : {v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_DONE,
                           v1::JOB_STATE_FAILED, v1::JOB_STATE_CANCELLED}) {
    EXPECT_EQ(job_state_from_text(job_state_text(state)), state);
  }
  EXPECT_EQ(job_state_text(v1::JOB_STATE_CANCELLED), "cancelled");
  EXPECT_FALSE(job_state_from_text("paused"));
}

}  // namespace
}  // namespace meniscus::storage
