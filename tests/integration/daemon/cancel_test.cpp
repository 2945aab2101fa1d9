// Cancelling: a running job stops within a second; a queued one never runs; the queue runs by
// priority, then in submission order.
#include <gtest/gtest.h>

#include <thread>

#include "daemon_harness.hpp"

namespace meniscus::testing {
namespace {

std::uint64_t submit_long_job(bus::Client& client, int priority = 0) {
  v1::SubmitJob submit;
  *submit.mutable_scene() = tiny_scene(50.0);
  submit.set_priority(priority);
  return client.submit_job(submit).job().id();
}

bool is_running(const v1::Job& job) {
  return job.state() == v1::JOB_STATE_RUNNING;
}

TEST(Cancel, ARunningJobStopsWithinASecondAndIsMarkedCancelled) {
  StartedDaemon started({"--progress-store-interval", "0.1"});
  auto& [dir, daemon, client] = started;
  const std::uint64_t job_id = submit_long_job(client);
  // In the sheared run, past the preparation.
  const v1::Job running = wait_for_job(
      client, job_id, [](const v1::Job& job) { return job.strain() > 0 || is_final(job); });
  ASSERT_EQ(running.state(), v1::JOB_STATE_RUNNING);

  const auto start = std::chrono::steady_clock::now();
  client.cancel_job(job_id);
  const v1::Job cancelled = wait_for_job(client, job_id, is_final, std::chrono::seconds(5));
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_LT(took, std::chrono::seconds(1));
  EXPECT_GT(cancelled.finished_unix_ms(), 0);
  try {
    client.get_result(job_id);
    ADD_FAILURE() << "a cancelled job has no result";
  } catch (const bus::RequestError& e) {
    EXPECT_EQ(e.error().code(), v1::Error::NOT_READY);
    EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
  }
  // Cancelling again changes nothing.
  EXPECT_EQ(client.cancel_job(job_id).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Cancel, QueuedJobsRunByPriorityThenInOrderAndACancelledOneNeverRuns) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const std::uint64_t first = submit_long_job(client);
  ASSERT_TRUE(is_running(wait_for_job(client, first, is_running)));
  const std::uint64_t low = submit_long_job(client, 0);
  const std::uint64_t high = submit_long_job(client, 5);
  const std::uint64_t high_later = submit_long_job(client, 5);
  const std::uint64_t never = submit_long_job(client, 9);

  const CommandResult cancelled_queued =
      run_cli({"cancel", std::to_string(never), "--api", daemon.api()});
  EXPECT_EQ(cancelled_queued.exit_code, 0) << cancelled_queued.err;
  EXPECT_EQ(cancelled_queued.out, "job " + std::to_string(never) + " cancelled\n");

  // Each cancel of the running job lets the next one in the queue start.
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> cancel_then_next = {
      {first, high}, {high, high_later}, {high_later, low}};
  for (const auto& [running, next] : cancel_then_next) {
    const CommandResult cancelled =
        run_cli({"cancel", std::to_string(running), "--api", daemon.api()});
    EXPECT_EQ(cancelled.exit_code, 0) << cancelled.err;
    EXPECT_TRUE(is_running(wait_for_job(client, next, is_running, std::chrono::seconds(10))))
        << "job " << next << " should run next";
  }
  const v1::Job never_ran = client.get_job(never);
  EXPECT_EQ(never_ran.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(never_ran.started_unix_ms(), 0);
  EXPECT_EQ(never_ran.attempts(), 0u);
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing
