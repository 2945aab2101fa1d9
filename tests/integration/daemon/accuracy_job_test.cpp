// Accuracy-targeted scenes through the CLI and the daemon: `submit --quote --json` needs no
// daemon and names the chosen knobs; a submitted targeted job runs the quoted configuration and
// its stored result says whether the target was met.
#include <gtest/gtest.h>

#include "daemon_harness.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/result.pb.h"

namespace meniscus::testing {
namespace {

// loosely_targeted_scene() as a file in the test's directory.
std::string write_targeted_scene(const TempDir& dir) {
  return write_scene(dir.path() / "targeted.json", loosely_targeted_scene());
}

TEST(AccuracyJobs, QuoteNeedsNoDaemonAndNamesTheChosenKnobs) {
  TempDir dir;
  const CommandResult quoted = run_cli(
      {"submit", write_targeted_scene(dir), "--quote", "--json", "--api", "tcp://127.0.0.1:1"});
  ASSERT_EQ(quoted.exit_code, 0) << quoted.err;
  for (const char* key : {"\"particles\"", "\"strain\"", "\"timestep_fraction\"",
                          "\"stiffness_level\"", "\"predicted_cpu_s\"", "\"predicted_mu_eff_err\""})
    EXPECT_NE(quoted.out.find(key), std::string::npos) << key << " missing in " << quoted.out;
  const auto quote = parse<v1::Quote>(quoted.out);
  EXPECT_TRUE(quote.feasible());
  EXPECT_LE(quote.predicted_mu_eff_err(), 0.03);
  const CommandResult text = run_cli({"submit", write_targeted_scene(dir), "--quote"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("predicted"), std::string::npos) << text.out;
}

TEST(AccuracyJobs, ATargetedJobRunsTheQuotedConfigurationAndReportsTheOutcome) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const std::string scene = write_targeted_scene(dir);
  const auto quote = parse<v1::Quote>(run_cli({"submit", scene, "--quote", "--json"}).out);
  const CommandResult submitted =
      run_cli({"submit", scene, "--watch", "--api", daemon.api(), "--events", daemon.events()});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err << daemon.log();
  const CommandResult jobs = run_cli({"jobs", "--api", daemon.api()});
  const CommandResult result = run_cli({"result", "1", "--json", "--api", daemon.api()});
  ASSERT_EQ(result.exit_code, 0) << result.err << jobs.out;
  const auto summary = parse<v1::Summary>(result.out);
  EXPECT_EQ(summary.particles(), quote.particles());
  EXPECT_DOUBLE_EQ(summary.planned_strain(), quote.strain());
  EXPECT_DOUBLE_EQ(summary.target_mu_eff_abs(), 0.03);
  EXPECT_TRUE(summary.has_accuracy_met());
  EXPECT_DOUBLE_EQ(summary.predicted_cpu_s(), quote.predicted_cpu_s());
}

}  // namespace
}  // namespace meniscus::testing
