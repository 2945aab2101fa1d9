// The synthetic annular log through `inspect` and through a daemon run, against its truth;
// kill -9 of the daemon during a paced and during a pipelined acquisition.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "acquire_support.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/experiment/sha256.hpp"

namespace meniscus::testing {
namespace {

const std::string kLog = example_log();
const std::string kCell = example_cell();
const std::string kSample = example_sample();

TEST(AcquisitionIntegration, InspectGivesEachIntervalsSteadyStateOfTheTruth) {
  const auto result = run_cli({"inspect", kLog, "--cell", kCell, "--sample", kSample, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto report = parse_json(result.out);
  EXPECT_EQ(report.fields().at("format").string_value(), "rheocompass");
  EXPECT_EQ(report.fields().at("encoding").string_value(), "utf-16le");
  const auto& blocks = report.fields().at("blocks").list_value();
  const auto truth = truth_steps();
  ASSERT_EQ(blocks.values_size(), static_cast<int>(truth.size()));
  for (int b = 0; b < blocks.values_size(); ++b) {
    SCOPED_TRACE(b);
    const auto& block = blocks.values(b).struct_value();
    for (const char* key : {"name", "columns", "units", "points", "invalid_points", "steady"}) {
      EXPECT_TRUE(block.fields().contains(key)) << key;
    }
    const auto& steady = block.fields().at("steady").struct_value();
    expect_matches_truth(number(steady, "mu_eff"), number(steady, "solid_fraction"),
                         number(steady, "inertial_number"), number(steady, "reduced_pressure"),
                         truth[b]);
  }
}

TEST(AcquisitionIntegration, InspectWithoutCellGivesNullSteadyStates) {
  const auto result = run_cli({"inspect", kLog, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto report = parse_json(result.out);
  const auto& block = report.fields().at("blocks").list_value().values(0).struct_value();
  EXPECT_EQ(block.fields().at("steady").kind_case(), google::protobuf::Value::kNullValue);
  EXPECT_EQ(number(block, "points"), 283);
}

TEST(AcquisitionIntegration, DaemonRunStoresTheTruthsSteadyStates) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const auto result =
      run_cli({"acquire", kLog, "--cell", kCell, "--sample", kSample, "--api", daemon.api(),
               "--outbox", (dir.path() / "outbox").string(), "--operator", "tester"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::uint64_t run_id = std::stoull(result.out);
  EXPECT_EQ(result.out, std::to_string(run_id) + "\n");  // the id alone

  const auto steady = run_steady(client, run_id);
  EXPECT_EQ(steady.run().state(), v1::RUN_STATE_FINISHED);
  EXPECT_EQ(steady.run().points(), 1003u);
  EXPECT_EQ(steady.run().file_sha256(), experiment::sha256_hex(experiment::read_file_bytes(kLog)));
  EXPECT_EQ(steady.run().operator_name(), "tester");
  const auto truth = truth_steps();
  ASSERT_EQ(steady.blocks_size(), static_cast<int>(truth.size()));
  for (int b = 0; b < steady.blocks_size(); ++b) {
    SCOPED_TRACE(b);
    ASSERT_TRUE(steady.blocks(b).has_steady()) << steady.blocks(b).note();
    const auto& s = steady.blocks(b).steady();
    expect_matches_truth(s, truth[b]);
    EXPECT_GT(s.mu_eff_std(), s.mu_eff_err());  // lab's std and the standard error both kept
  }
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM derived_samples"), 1003);
  EXPECT_EQ(
      count(daemon.db_path(), "SELECT COUNT(*) FROM steady_states WHERE source = 'experiment'"), 7);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "outbox"));

  const auto listed = run_cli({"runs", "--json", "--api", daemon.api()});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("\"points\": 1003"), std::string::npos) << listed.out;
  const auto shown = run_cli({"steady", std::to_string(run_id), "--json", "--api", daemon.api()});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("mu_eff_err"), std::string::npos);
}

// Kills the daemon (-9) once samples are arriving (a loaded machine may take long to start the
// client); returns how many were stored then. The caller stays down longer than the bus client's
// 3 attempts of --timeout, so that what was in flight must fail and be resent by acquire.
std::int64_t kill_once_samples_arrive(Daemon& daemon) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::int64_t stored = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(daemon.db_path())) {
      try {
        stored = count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples");
      } catch (const std::exception&) {
        stored = 0;  // the schema may not be there yet
      }
    }
    if (stored >= 20) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  daemon.kill_hard();
  return stored;
}

// The log's 1003 points stored exactly once in one finished run.
void expect_every_point_once(const Daemon& daemon) {
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples"), 1003);
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(DISTINCT seq) FROM raw_samples"), 1003);
  EXPECT_EQ(count(daemon.db_path(), "SELECT MAX(seq) FROM raw_samples"), 1003);
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM derived_samples"), 1003);
  EXPECT_EQ(
      count(daemon.db_path(), "SELECT COUNT(*) FROM experiment_runs WHERE status = 'finished'"), 1);
}

// Runs acquire (with `extra` options) on the example log, kills the daemon once samples arrive,
// keeps it down for 2 s and restarts it; returns acquire's result once it has finished.
CommandResult acquire_through_a_kill(Daemon& daemon, const TempDir& dir,
                                     const std::vector<std::string>& extra) {
  CommandResult result;
  std::vector<std::string> args = {
      "acquire", kLog,    "--cell",     kCell,      "--sample",
      kSample,   "--api", daemon.api(), "--outbox", (dir.path() / "outbox").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  std::thread acquire([&] { result = run_cli(args); });
  const std::int64_t stored = kill_once_samples_arrive(daemon);
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  daemon.start();
  acquire.join();
  EXPECT_GE(stored, 20) << "no samples arrived within 30 s";
  EXPECT_LT(stored, 1003) << "the acquisition ended before the kill";
  return result;
}

TEST(AcquisitionIntegration, KilledDaemonLosesAndDuplicatesNothing) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  // About 500 s of log at 250x: two seconds of acquisition, small batches so that many are in
  // flight when the daemon dies.
  const CommandResult result = acquire_through_a_kill(
      daemon, dir, {"--speed", "250", "--timeout", "0.5", "--retry-for", "60"});
  ASSERT_FALSE(::testing::Test::HasFailure());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("retrying"), std::string::npos)
      << "the kill missed the acquisition; stderr: " << result.err;
  expect_every_point_once(daemon);
}

TEST(AcquisitionIntegration, KilledDaemonDuringAPipelinedAcquisitionLosesAndDuplicatesNothing) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  // As fast as the daemon acknowledges, three-sample batches, three in flight: batches are lost
  // in the daemon's socket and in its uncommitted transaction when it dies.
  const CommandResult result = acquire_through_a_kill(
      daemon, dir, {"--batch", "3", "--in-flight", "3", "--timeout", "0.5", "--retry-for", "60"});
  ASSERT_FALSE(::testing::Test::HasFailure());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("retrying from sample"), std::string::npos)
      << "the kill missed the acquisition; stderr: " << result.err;
  expect_every_point_once(daemon);
  // Every block analysed once complete, whatever the kill cut: the truth's steady states.
  const auto steady = run_steady(client, std::stoull(result.out));
  expect_blocks_match_truth(steady);
}

}  // namespace
}  // namespace meniscus::testing
