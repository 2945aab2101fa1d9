// Through the CLI: submit, watch, result; the stored result is what a local run gives.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "daemon_harness.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/output.hpp"

namespace meniscus::testing {
namespace {

v1::Summary parse_summary(const std::string& json) {
  v1::Summary summary;
  const auto status = proto::from_json(json, summary, proto::UnknownFields::kRejected);
  EXPECT_TRUE(status.ok()) << status.ToString() << "\n" << json;
  return summary;
}

TEST(SubmitWatchResult, TheStoredResultEqualsALocalRunOfTheSameScene) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;

  const CommandResult submitted = run_cli(
      {"submit", tiny_scene_path(), "--api", daemon.api(), "--name", "tiny", "--tag", "test"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::string job_id = submitted.out.substr(0, submitted.out.find('\n'));
  ASSERT_FALSE(job_id.empty());
  EXPECT_EQ(submitted.out, job_id + "\n");  // the id alone, for scripts
  EXPECT_EQ(std::to_string(std::stoull(job_id)), job_id);

  const CommandResult watched =
      run_cli({"watch", job_id, "--api", daemon.api(), "--events", daemon.events()});
  ASSERT_EQ(watched.exit_code, 0) << watched.err << "\n" << daemon.log();
  EXPECT_NE(watched.out.find("job " + job_id + " done"), std::string::npos) << watched.out;

  const CommandResult json = run_cli({"result", job_id, "--json", "--api", daemon.api()});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const CommandResult csv = run_cli({"result", job_id, "--csv", "--api", daemon.api()});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const CommandResult table = run_cli({"result", job_id, "--api", daemon.api()});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("mu_eff"), std::string::npos);
  const CommandResult jobs = run_cli({"jobs", "--api", daemon.api()});
  ASSERT_EQ(jobs.exit_code, 0) << jobs.err;
  EXPECT_NE(jobs.out.find("done"), std::string::npos) << jobs.out;
  EXPECT_NE(jobs.out.find("tiny"), std::string::npos) << jobs.out;
  EXPECT_EQ(daemon.terminate(), 0);

  const runner::RunResult local = run_locally(tiny_scene());
  ASSERT_EQ(local.summary.status(), "ok");
  const v1::Summary remote = parse_summary(json.out);
  std::string difference;
  google::protobuf::util::MessageDifferencer differencer;
  differencer.ReportDifferencesToString(&difference);
  EXPECT_TRUE(differencer.Compare(without_timings(remote), without_timings(local.summary)))
      << difference;
  // The fields of summary.json, written the same way (nulls included).
  EXPECT_NE(json.out.find("\"reduced_pressure\": null"), std::string::npos) << json.out;

  std::ostringstream local_csv;
  runner::write_series_csv(local_csv, local.series);
  EXPECT_EQ(csv.out, local_csv.str());
}

TEST(SubmitWatchResult, AResultIsRefusedWithOneLineWhileTheJobRuns) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  v1::SubmitJob submit;
  *submit.mutable_scene() = tiny_scene(50.0);
  const std::uint64_t job_id = client.submit_job(submit).job().id();

  const CommandResult result = run_cli({"result", std::to_string(job_id), "--api", daemon.api()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(result.out.empty());
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find("no result yet"), std::string::npos) << result.err;

  const CommandResult missing = run_cli({"result", "999", "--api", daemon.api()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no job 999"), std::string::npos) << missing.err;
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(SubmitWatchResult, WatchFallsBackToPollingWhenNoEventsArrive) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const std::string nowhere = "tcp://127.0.0.1:" + std::to_string(free_port());
  const CommandResult watched =
      run_cli({"submit", tiny_scene_path(), "--watch", "--api", daemon.api(), "--events", nowhere});
  ASSERT_EQ(watched.exit_code, 0) << watched.err << "\n" << daemon.log();
  EXPECT_NE(watched.out.find("done: mu_eff"), std::string::npos) << watched.out;
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(SubmitWatchResult, ABadSceneFileIsRefusedWithTheFieldNamed) {
  TempDir dir;
  const auto bad = dir.path() / "bad.json";
  std::ofstream(bad) << R"({"name": "x", "grains": {"count": 10, "colour": "red"}})";
  const CommandResult submitted = run_cli({"submit", bad.string(), "--api", "tcp://127.0.0.1:1"});
  EXPECT_EQ(submitted.exit_code, 2);
  EXPECT_NE(submitted.err.find("colour"), std::string::npos) << submitted.err;
}

TEST(SubmitWatchResult, WithoutADaemonTheClientSaysSoAndExitsOne) {
  const CommandResult jobs = run_cli(
      {"jobs", "--api", "tcp://127.0.0.1:" + std::to_string(free_port()), "--timeout", "0.2"});
  EXPECT_EQ(jobs.exit_code, 1);
  EXPECT_NE(jobs.err.find("no reply"), std::string::npos) << jobs.err;
}

}  // namespace
}  // namespace meniscus::testing
