// meniscusd with `--executor slurm` against a real single-node Slurm (deploy/slurm-local.sh,
// started once for these tests and stopped after them): results equal to local runs, a cancel
// that reaches Slurm, a job killed under Slurm that resumes from its checkpoint, and a daemon
// restart that loses no job; and the partition's cost calibration, measured as a Slurm job.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "daemon_harness.hpp"

namespace meniscus::testing {
namespace {

using namespace std::chrono_literals;

struct ShellResult {
  int status = -1;
  std::string out;  // standard output and error
};

ShellResult run_shell(const std::string& command) {
  ShellResult result;
  if (FILE* pipe = popen((command + " 2>&1").c_str(), "r")) {
    char buffer[4096];
    while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) result.out.append(buffer, n);
    result.status = pclose(pipe);
  }
  return result;
}

std::string shell_output(const std::string& command) {
  return run_shell(command).out;
}

// Runs deploy/slurm-local.sh; returns its output.
std::string slurm_local(const std::string& verb) {
  const ShellResult r = run_shell("bash '" MENISCUS_SLURM_LOCAL "' " + verb);
  if (r.status != 0) throw std::runtime_error("slurm-local.sh " + verb + " failed:\n" + r.out);
  return r.out;
}

// One local cluster for the whole suite; its SLURM_CONF is inherited by the daemons.
class LocalSlurm : public ::testing::Environment {
 public:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "a local Slurm needs root";
    setenv("MENISCUS_SLURM_DIR", (state_.path() / "slurm").c_str(), 1);
    const std::string out = slurm_local("start");
    const auto at = out.find("SLURM_CONF=");
    ASSERT_NE(at, std::string::npos) << out;
    std::string conf = out.substr(at + 11, out.find('\n', at) - at - 11);
    if (!conf.empty() && conf.front() == '\'') conf = conf.substr(1, conf.size() - 2);
    setenv("SLURM_CONF", conf.c_str(), 1);
    started_ = true;
  }
  void TearDown() override {
    if (started_) slurm_local("stop");
  }

 private:
  TempDir state_;
  bool started_ = false;
};

const auto* const kSlurm = ::testing::AddGlobalTestEnvironment(new LocalSlurm);

std::vector<std::string> slurm_args(const std::filesystem::path& spool) {
  return {"--executor",
          "slurm",
          "--spool",
          spool.string(),
          "--slurm-poll-interval",
          "0.2",
          "--progress-store-interval",
          "0.1",
          "--checkpoint-interval",
          "0.5",
          "--slurm-min-time",
          "10"};
}

std::uint64_t submit_scene(bus::Client& client, const v1::Scene& scene) {
  v1::SubmitJob request;
  *request.mutable_scene() = scene;
  return client.submit_job(request).job().id();
}

std::optional<std::uint64_t> slurm_id_of(const std::filesystem::path& spool, std::uint64_t job) {
  std::ifstream in(spool / ("job-" + std::to_string(job)) / "slurm.id");
  std::uint64_t id = 0;
  if (in >> id) return id;
  return std::nullopt;
}

// Waits until the job's folder names its Slurm job and Slurm runs it.
std::uint64_t wait_until_running_under_slurm(bus::Client& client,
                                             const std::filesystem::path& spool,
                                             std::uint64_t job_id) {
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (const auto id = slurm_id_of(spool, job_id)) {
      const std::string state = shell_output("squeue -h -o %T -j " + std::to_string(*id));
      if (state.find("RUNNING") != std::string::npos && client.get_job(job_id).strain() > 0)
        return *id;
    }
    std::this_thread::sleep_for(100ms);
  }
  ADD_FAILURE() << "job " << job_id << " never ran under Slurm";
  return 0;
}

// A daemon on the Slurm executor, its database and spool in a fresh folder.
class SlurmExecutor : public ::testing::Test {
 protected:
  std::filesystem::path spool() const { return dir_.path() / "spool"; }
  void start_daemon(const std::vector<std::string>& extra_args = {}) {
    std::vector<std::string> args = slurm_args(spool());
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    daemon_.emplace(dir_.path(), args);
    daemon_->start();
    client_.emplace(daemon_->client_options());
  }
  void stop_daemon() {
    client_.reset();
    EXPECT_EQ(daemon_->terminate(), 0);
    daemon_.reset();
  }
  bus::Client& client() { return *client_; }
  std::uint64_t submit(const v1::Scene& scene) { return submit_scene(*client_, scene); }
  std::uint64_t wait_until_running(std::uint64_t job_id) {
    return wait_until_running_under_slurm(*client_, spool(), job_id);
  }
  // Waits for the job's end: done, with the physics of the same scene run here.
  void expect_done_as_locally(std::uint64_t job_id, const v1::Scene& scene) {
    const v1::Job job = wait_for_job(*client_, job_id, is_final, 180s);
    ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << "\n" << daemon_->log();
    const v1::Summary remote = client_->get_result(job_id).summary();
    const runner::RunResult local = run_locally(scene);
    EXPECT_EQ(without_timings(remote).SerializeAsString(),
              without_timings(local.summary).SerializeAsString())
        << "mu_eff " << remote.mu_eff() << " vs " << local.summary.mu_eff();
  }
  std::string log() const { return daemon_->log(); }
  std::filesystem::path db_path() const { return daemon_->db_path(); }

 private:
  TempDir dir_;
  std::optional<Daemon> daemon_;
  std::optional<bus::Client> client_;
};

TEST_F(SlurmExecutor, AFourCellCampaignEndsWithTheResultsOfLocalRuns) {
  start_daemon();
  v1::SubmitCampaign campaign;
  campaign.set_name("four tiny cells on Slurm");
  std::vector<v1::Scene> scenes;
  for (int i = 0; i < 4; ++i) {
    v1::Scene scene = tiny_scene(0.6 + 0.2 * i);
    scene.mutable_run()->set_seed(static_cast<std::uint32_t>(1 + i));
    scenes.push_back(scene);
    v1::CampaignCellScene& cell = *campaign.add_cells();
    (*cell.mutable_grid()->mutable_fields())["run.strain"].set_number_value(0.6 + 0.2 * i);
    *cell.mutable_scene() = scene;
  }
  const v1::SubmitCampaignReply submitted = client().submit_campaign(campaign);
  ASSERT_EQ(submitted.campaign().cells_size(), 4);
  for (int i = 0; i < 4; ++i)
    expect_done_as_locally(submitted.campaign().cells(i).job(),
                           scenes[static_cast<std::size_t>(i)]);
  const v1::CampaignStatus status = client().get_campaign(submitted.campaign().id());
  EXPECT_EQ(status.done(), 4u);
  for (const auto& cell : status.cells()) {
    EXPECT_EQ(cell.state(), "done");
    EXPECT_GT(cell.job_finished_unix_ms(), cell.job_started_unix_ms());
  }
  EXPECT_FALSE(std::filesystem::exists(spool() / "job-1")) << "the spool kept a finished job";
  stop_daemon();
}

TEST_F(SlurmExecutor, CancelOfARunningJobReachesSlurm) {
  start_daemon();
  const std::uint64_t job_id = submit(tiny_scene(100.0));
  const std::uint64_t slurm_id = wait_until_running(job_id);
  ASSERT_NE(slurm_id, 0u);
  client().cancel_job(job_id);
  const v1::Job job = wait_for_job(client(), job_id, is_final, 30s);
  EXPECT_EQ(job.state(), v1::JOB_STATE_CANCELLED) << job.message();
  const std::string queue = shell_output("squeue -h -o '%i %T' -j " + std::to_string(slurm_id));
  EXPECT_EQ(queue.find("RUNNING"), std::string::npos) << queue;
  EXPECT_EQ(queue.find("PENDING"), std::string::npos) << queue;
  stop_daemon();
}

TEST_F(SlurmExecutor, AJobKilledUnderSlurmResumesFromItsCheckpoint) {
  start_daemon();
  const v1::Scene scene = tiny_scene(6.0);
  const std::uint64_t job_id = submit(scene);
  const std::uint64_t slurm_id = wait_until_running(job_id);
  ASSERT_NE(slurm_id, 0u);
  const auto checkpoint = spool() / ("job-" + std::to_string(job_id)) / "checkpoint.bin";
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!std::filesystem::exists(checkpoint) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  // Killed from outside the daemon: Slurm ends it CANCELLED, and nobody asked for that.
  shell_output("scancel --signal=KILL " + std::to_string(slurm_id));
  expect_done_as_locally(job_id, scene);
  EXPECT_NE(log().find("submitting again from its checkpoint"), std::string::npos) << log();
  stop_daemon();
}

TEST_F(SlurmExecutor, ADaemonRestartedWhileJobsRunLosesNone) {
  start_daemon();
  const std::vector<v1::Scene> scenes = {tiny_scene(3.0), tiny_scene(3.5)};
  std::vector<std::uint64_t> ids;
  for (const auto& scene : scenes) ids.push_back(submit(scene));
  for (const auto id : ids) ASSERT_NE(wait_until_running(id), 0u);
  stop_daemon();
  start_daemon();
  for (std::size_t i = 0; i < ids.size(); ++i) expect_done_as_locally(ids[i], scenes[i]);
  EXPECT_NE(log().find("following Slurm job"), std::string::npos) << log();
  stop_daemon();
}

TEST_F(SlurmExecutor, ThePartitionIsCalibratedByASlurmJobAndRefinedByItsJobs) {
  start_daemon({"--calibrate", "on", "--slurm-partition", "debug"});
  const auto measured = wait_for_calibration(
      db_path(), "slurm:debug", [](const v1::CostCalibration&) { return true; }, 180s);
  ASSERT_TRUE(measured.has_value()) << log();
  EXPECT_GT(measured->benchmark_cpu_s(), 0);
  // It ran as a Slurm job of its own name, and its folder is gone once stored.
  const std::string text = log();
  const std::string said = "the benchmark submitted to Slurm as job ";
  const auto at = text.find(said);
  ASSERT_NE(at, std::string::npos) << text;
  const auto id_at = at + said.size();
  const std::string slurm_id = text.substr(id_at, text.find('\n', id_at) - id_at);
  const std::string record = shell_output("scontrol show job -o " + slurm_id);
  EXPECT_NE(record.find("JobName=meniscus-calibration"), std::string::npos) << record;
  EXPECT_FALSE(std::filesystem::exists(spool() / "calibration-debug"));

  v1::Request quote;
  *quote.mutable_quote_scene()->mutable_scene() = tiny_scene();
  const std::string label = client().call(quote).quote_scene().quote().calibration();
  EXPECT_EQ(label.rfind("slurm:debug (", 0), 0u) << label;

  const std::uint64_t job_id = submit(tiny_scene());
  const v1::Job job = wait_for_job(client(), job_id, is_final, 120s);
  ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << log();
  EXPECT_TRUE(wait_for_calibration(
                  db_path(), "slurm:debug",
                  [](const v1::CostCalibration& c) { return c.jobs_folded_in() == 1; }, 10s)
                  .has_value())
      << log();
  stop_daemon();
}

}  // namespace
}  // namespace meniscus::testing
