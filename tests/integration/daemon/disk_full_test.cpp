// The database's disk fills while a job runs, then has room again: the job's result is kept and
// stored once there is room, requests meanwhile are answered UNAVAILABLE (clients wait and
// resend), and the daemon goes on without a restart. The full disk is simulated by
// disk_full_shim (LD_PRELOAD): writes to the database fail with ENOSPC while a flag file exists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "daemon_harness.hpp"

namespace meniscus::testing {
namespace {

using namespace std::chrono_literals;

bool wait_for_log(const Daemon& daemon, const std::string& text, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (daemon.log().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

TEST(DiskFull, AJobsResultWaitsForRoomAndIsStoredWithoutARestart) {
  TempDir dir;
  const auto flag = dir.path() / "disk-is-full";
  setenv("LD_PRELOAD", MENISCUS_DISK_FULL_SHIM, 1);
  setenv("MENISCUS_TEST_DISK_FULL_FLAG", flag.c_str(), 1);
  setenv("MENISCUS_TEST_DISK_FULL_MATCH", "meniscus.db", 1);
  // Under the sanitizer build the shim comes before libasan in the load order, which is fine.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_before = asan != nullptr ? asan : "";
  setenv("ASAN_OPTIONS", (asan_before + ":verify_asan_link_order=0").c_str(), 1);
  Daemon daemon(dir.path());
  daemon.start();  // the child took the environment at fork
  if (asan != nullptr) {
    setenv("ASAN_OPTIONS", asan_before.c_str(), 1);
  } else {
    unsetenv("ASAN_OPTIONS");
  }
  unsetenv("LD_PRELOAD");
  unsetenv("MENISCUS_TEST_DISK_FULL_FLAG");
  unsetenv("MENISCUS_TEST_DISK_FULL_MATCH");
  bus::Client client(daemon.client_options());

  v1::SubmitJob submit;
  *submit.mutable_scene() = tiny_scene(3.0);
  const std::uint64_t job = client.submit_job(submit).job().id();
  ASSERT_EQ(
      wait_for_job(client, job, [](const v1::Job& j) { return j.state() != v1::JOB_STATE_QUEUED; })
          .state(),
      v1::JOB_STATE_RUNNING);
  std::ofstream(flag) << "full\n";  // the disk fills while the job runs

  ASSERT_TRUE(wait_for_log(daemon, "its result: ", 120s)) << daemon.log();
  EXPECT_NE(daemon.log().find("kept in memory"), std::string::npos);
  EXPECT_EQ(client.get_job(job).state(), v1::JOB_STATE_RUNNING);  // reads go on
  v1::SubmitJob another;
  *another.mutable_scene() = tiny_scene();
  try {
    client.submit_job(another, "while-full");
    ADD_FAILURE() << "a submit was stored on a full disk";
  } catch (const bus::RequestError& e) {
    EXPECT_EQ(e.error().code(), v1::Error::UNAVAILABLE) << e.what();
    EXPECT_NE(std::string(e.what()).find("meniscus.db"), std::string::npos) << e.what();
  }

  std::filesystem::remove(flag);  // room again
  const v1::Job done = wait_for_job(client, job, is_final, 30s);
  EXPECT_EQ(done.state(), v1::JOB_STATE_DONE) << done.message();
  EXPECT_NO_THROW(client.get_result(job));
  EXPECT_TRUE(wait_for_log(daemon, "stored after all", 5s));
  // The resend of the refused submit now goes through.
  const std::uint64_t later = client.submit_job(another, "while-full").job().id();
  EXPECT_EQ(wait_for_job(client, later, is_final).state(), v1::JOB_STATE_DONE);
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing
