// The Slurm executor's text: batch scripts, time limits, and the parsing of sbatch, squeue and
// scontrol output as Slurm 22.05 prints it (the local cluster of deploy/slurm-local.sh).
#include <gtest/gtest.h>

#include "slurm_commands.hpp"

namespace meniscus::daemon {
namespace {

TEST(SlurmCommands, BatchScriptExecsTheWorkerWithQuotedArguments) {
  SlurmSettings settings;
  settings.partition = "debug";
  settings.cpus_per_job = 2;
  settings.extra_sbatch_lines = {"#SBATCH --qos=short"};
  BatchJob job;
  job.job_id = 42;
  job.job_dir = "/spool/job-42";
  job.worker_argv = {"/opt/meniscus/bin/meniscusd", "worker", "--job-dir", "/spool/it's here"};
  job.time_limit_min = 17;
  const std::string script = batch_script(job, settings);
  EXPECT_EQ(script.rfind("#!/bin/sh\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --job-name=meniscus-42\n", "#SBATCH --output=/spool/job-42/slurm.out\n",
        "#SBATCH --open-mode=append\n", "#SBATCH --requeue\n", "#SBATCH --cpus-per-task=2\n",
        "#SBATCH --time=17\n", "#SBATCH --partition=debug\n", "#SBATCH --qos=short\n",
        "#SBATCH --signal=B:TERM@90\n"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(script.find("--account"), std::string::npos);
  // The last line replaces the shell by the worker, the quote inside a path kept intact.
  EXPECT_NE(script.find("exec '/opt/meniscus/bin/meniscusd' 'worker' '--job-dir' "
                        "'/spool/it'\\''s here'\n"),
            std::string::npos)
      << script;
}

TEST(SlurmCommands, TimeLimitFromTheQuoteWithMarginFloorAndDoubling) {
  SlurmSettings settings;                               // margin 3, floor 5 min, one CPU
  EXPECT_EQ(time_limit_minutes(10, 1, settings), 5);    // 0.5 min -> the floor
  EXPECT_EQ(time_limit_minutes(600, 1, settings), 30);  // 10 min x 3
  EXPECT_EQ(time_limit_minutes(601, 1, settings), 31);  // rounded up
  EXPECT_EQ(time_limit_minutes(600, 2, settings), 60);  // a second attempt after TIMEOUT
  settings.cpus_per_job = 4;
  EXPECT_EQ(time_limit_minutes(2400, 1, settings), 30);      // the CPU time shared by 4 cores
  EXPECT_EQ(time_limit_minutes(1e30, 1, settings), 525600);  // capped, no overflow
}

TEST(SlurmCommands, ParsesSbatchSqueueAndScontrol) {
  EXPECT_EQ(parse_sbatch_id("123\n"), 123u);
  EXPECT_EQ(parse_sbatch_id("77;cluster\n"), 77u);
  EXPECT_FALSE(parse_sbatch_id("sbatch: error: Batch job submission failed\n"));
  EXPECT_FALSE(parse_sbatch_id(""));
  EXPECT_FALSE(parse_sbatch_id("99999999999999999999999\n"));

  const auto queue =
      parse_squeue("1 RUNNING meniscus-4\n2 PENDING meniscus-5\n\n3 COMPLETED wrap\ngarbage\n");
  ASSERT_EQ(queue.size(), 3u);
  EXPECT_EQ(queue.at(1).state, "RUNNING");
  EXPECT_EQ(queue.at(1).name, "meniscus-4");
  EXPECT_EQ(queue.at(2).state, "PENDING");
  EXPECT_EQ(queue.at(3).state, "COMPLETED");
  EXPECT_EQ(queue.at(3).name, "wrap");

  const auto record = parse_scontrol_job(
      "JobId=7 JobName=meniscus-7 UserId=root(0) Priority=1 JobState=PENDING Reason=BeginTime "
      "Dependency=(null) Requeue=1 Restarts=1 BatchFlag=1 ExitCode=0:0\n");
  ASSERT_TRUE(record);
  EXPECT_EQ(record->state, "PENDING");
  EXPECT_EQ(record->name, "meniscus-7");
  EXPECT_EQ(record->reason, "BeginTime");
  EXPECT_EQ(record->restarts, 1);
  EXPECT_FALSE(parse_scontrol_job("slurm_load_jobs error: Invalid job id specified\n"));
}

TEST(SlurmCommands, ActiveAndEndedStates) {
  for (const char* s : {"PENDING", "RUNNING", "COMPLETING", "CONFIGURING", "REQUEUED", "SUSPENDED"})
    EXPECT_TRUE(slurm_state_is_active(s)) << s;
  for (const char* s : {"COMPLETED", "CANCELLED", "CANCELLED by 0", "FAILED", "TIMEOUT",
                        "NODE_FAIL", "PREEMPTED", "OUT_OF_MEMORY", "BOOT_FAIL"})
    EXPECT_FALSE(slurm_state_is_active(s)) << s;
}

}  // namespace
}  // namespace meniscus::daemon
