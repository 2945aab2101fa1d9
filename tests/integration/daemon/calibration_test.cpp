// meniscusd's own cost calibration: a fresh daemon quotes with the shipped (or cached)
// coefficients and says it is measuring, stores the calibration of its machine once the benchmark
// ran, names it in QuoteScene (and `submit --quote --daemon-model`), fixes it with a targeted job
// at submission, and refines it with the CPU time of the finished job.
#include <gtest/gtest.h>

#include "daemon_harness.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/storage/calibration_store.hpp"

namespace meniscus::testing {
namespace {

using namespace std::chrono_literals;

std::string quoted_calibration(bus::Client& client) {
  v1::Request request;
  *request.mutable_quote_scene()->mutable_scene() = loosely_targeted_scene();
  const v1::Reply reply = client.call(request);
  EXPECT_TRUE(reply.has_quote_scene()) << reply.DebugString();
  return reply.quote_scene().quote().calibration();
}

TEST(DaemonCalibration, AFreshDaemonMeasuresItsMachineQuotesWithItAndRefinesItByJobs) {
  StartedDaemon started({"--calibrate", "on"});
  auto& [dir, daemon, client] = started;
  const std::string host = accuracy::this_machine().machine;
  EXPECT_NE(quoted_calibration(client).find("meniscusd is measuring the calibration of " + host),
            std::string::npos);

  const auto measured = wait_for_calibration(
      daemon.db_path(), host, [](const v1::CostCalibration&) { return true; }, 180s);
  ASSERT_TRUE(measured.has_value()) << daemon.log();
  EXPECT_EQ(measured->cpu_model(), accuracy::this_machine().cpu_model);
  EXPECT_GT(measured->benchmark_cpu_s(), 0);
  EXPECT_EQ(measured->jobs_folded_in(), 0u);
  EXPECT_EQ(quoted_calibration(client), accuracy::describe(*measured));
  const std::string scene = write_scene(dir.path() / "targeted.json", loosely_targeted_scene());
  const CommandResult cli =
      run_cli({"submit", scene, "--quote", "--daemon-model", "--api", daemon.api()});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  EXPECT_NE(cli.out.find("calibration: " + accuracy::describe(*measured) + "\n"), std::string::npos)
      << cli.out;

  v1::SubmitJob submit;
  *submit.mutable_scene() = loosely_targeted_scene();
  const std::uint64_t job_id = client.submit_job(submit).job().id();
  const v1::Job job = wait_for_job(client, job_id, is_final, 120s);
  ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << daemon.log();
  {
    storage::Database db = storage::Database::open(daemon.db_path().string());
    const auto fixed = storage::CalibrationStore(db).of_job(job_id);
    ASSERT_TRUE(fixed.has_value());
    EXPECT_EQ(fixed->SerializeAsString(), measured->SerializeAsString());
  }
  const auto refined = wait_for_calibration(
      daemon.db_path(), host, [](const v1::CostCalibration& c) { return c.jobs_folded_in() == 1; },
      10s);
  ASSERT_TRUE(refined.has_value()) << daemon.log();
  EXPECT_NE(refined->cpu_s_per_particle_step(), measured->cpu_s_per_particle_step());
  EXPECT_EQ(refined->capillary_cost_factor(), measured->capillary_cost_factor());  // a dry job
  EXPECT_NE(quoted_calibration(client).find("refined by 1 jobs"), std::string::npos);
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing
