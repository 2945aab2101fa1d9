// Stopping the daemon in the middle of a job: kill -9 (resume from the last periodic checkpoint)
// and SIGTERM (checkpoint on the way out). Either way the job finishes once, with the result of
// a run that was never interrupted.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "daemon_harness.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/job_store.hpp"

namespace meniscus::testing {
namespace {

void expect_same_series(const std::vector<v1::SeriesPoint>& stored,
                        const std::vector<runner::SeriesRow>& local) {
  ASSERT_EQ(stored.size(), local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    EXPECT_EQ(stored[i].seq(), i);
    EXPECT_EQ(stored[i].strain(), local[i].strain) << "row " << i;
    EXPECT_EQ(stored[i].mu_eff(), local[i].mu_eff) << "row " << i;
    EXPECT_EQ(stored[i].solid_fraction(), local[i].solid_fraction) << "row " << i;
  }
}

void expect_same_result(const v1::GetResultReply& stored, const v1::Scene& scene) {
  const runner::RunResult local = run_locally(scene);
  std::string difference;
  google::protobuf::util::MessageDifferencer differencer;
  differencer.ReportDifferencesToString(&difference);
  EXPECT_TRUE(
      differencer.Compare(without_timings(stored.summary()), without_timings(local.summary)))
      << difference;
  expect_same_series({stored.series().begin(), stored.series().end()}, local.series);
}

void expect_database_sound(const std::filesystem::path& db_path, std::uint64_t job_id) {
  storage::Database db = storage::Database::open(db_path.string());
  storage::Statement check = db.prepare("PRAGMA integrity_check");
  ASSERT_TRUE(check.step());
  EXPECT_EQ(check.column_text(0), "ok");
  storage::Statement jobs = db.prepare("SELECT count(*) FROM jobs");
  jobs.step();
  EXPECT_EQ(jobs.column_int(0), 1) << "a job was lost or duplicated";
  storage::Statement rows = db.prepare(
      "SELECT count(*), count(DISTINCT seq), max(seq) + 1 FROM simulation_samples WHERE job_id = "
      "?");
  rows.bind(1, job_id);
  rows.step();
  EXPECT_EQ(rows.column_int(0), rows.column_int(1));
  EXPECT_EQ(rows.column_int(0), rows.column_int(2));
}

TEST(Restart, AJobKilledWithSigkillFinishesAfterRestartWithTheSameResult) {
  TempDir dir;
  // Long enough that an idle machine cannot finish it between two polls of its progress.
  const v1::Scene scene = tiny_scene(3.0);
  const std::vector<std::string> flags = frequent_checkpoint_flags();
  const std::uint64_t job_id = kill_after_a_checkpoint(dir.path(), scene, flags);
  ASSERT_NE(job_id, 0u);
  Daemon daemon(dir.path(), flags);
  daemon.start();
  bus::Client client(daemon.client_options());
  const v1::Job job = wait_for_job(client, job_id, is_final);
  ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << "\n" << daemon.log();
  EXPECT_EQ(job.attempts(), 2u);
  EXPECT_EQ(client.list_jobs().size(), 1u);
  const v1::GetResultReply stored = client.get_result(job_id, true);
  EXPECT_EQ(daemon.terminate(), 0);
  EXPECT_NE(daemon.log().find("resumed from its checkpoint"), std::string::npos);

  expect_same_result(stored, scene);
  expect_database_sound(daemon.db_path(), job_id);
}

TEST(Restart, SigtermCheckpointsExitsZeroAndTheJobResumesOnStart) {
  TempDir dir;
  const v1::Scene scene = tiny_scene();
  const std::vector<std::string> flags = {"--progress-store-interval", "0.1"};
  std::uint64_t job_id = 0;
  {
    Daemon daemon(dir.path(), flags);  // no periodic checkpoint: only the one on SIGTERM
    daemon.start();
    bus::Client client(daemon.client_options());
    v1::SubmitJob submit;
    *submit.mutable_scene() = scene;
    job_id = client.submit_job(submit).job().id();
    const v1::Job job = wait_for_job(
        client, job_id, [](const v1::Job& j) { return j.strain() > 0.2 || is_final(j); });
    ASSERT_FALSE(is_final(job)) << "the job ended before it could be stopped";
    EXPECT_EQ(daemon.terminate(), 0) << daemon.log();
  }
  {
    storage::Database db = storage::Database::open((dir.path() / "meniscus.db").string());
    storage::JobStore store(db);
    EXPECT_EQ(store.find_job(job_id)->state(), v1::JOB_STATE_RUNNING);
    EXPECT_TRUE(store.checkpoint(job_id)) << "no checkpoint was stored on SIGTERM";
  }
  Daemon daemon(dir.path(), flags);
  daemon.start();
  bus::Client client(daemon.client_options());
  const v1::Job job = wait_for_job(client, job_id, is_final);
  ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << "\n" << daemon.log();
  const v1::GetResultReply stored = client.get_result(job_id, true);
  EXPECT_EQ(daemon.terminate(), 0);

  expect_same_result(stored, scene);
  expect_database_sound(daemon.db_path(), job_id);
}

}  // namespace
}  // namespace meniscus::testing
