// meniscusd's comparator on loopback: a quick wet simulation and a replayed one-step log give a
// stored and published comparison equal to one recomputed from the stored steady states, within
// 50 ms of the steady state; with auto_simulate, exactly one simulation, the scene `meniscus scene
// auto` prints for the same state, and then the comparison.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cmath>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../daemon/daemon_harness.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/bus/client.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/comparator.hpp"
#include "meniscus/twin/stored_points.hpp"

namespace meniscus::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string data(const char* name) {
  return (fs::path(MENISCUS_TEST_DATA_DIR) / name).string();
}

CommandResult replay(const Daemon& daemon, const fs::path& dir) {
  return run_cli({"acquire", data("annular-one-step-i0.0114.csv"), "--cell", data("cell.json"),
                  "--sample", data("sample.json"), "--speed", "1000", "--api", daemon.api(),
                  "--outbox", (dir / "outbox").string()});
}

// The scene `meniscus scene auto` prints for the replayed log's steady state, as `meniscus inspect
// --json` gives it.
v1::Scene printed_auto_scene(const fs::path& dir) {
  const CommandResult inspected =
      run_cli({"inspect", data("annular-one-step-i0.0114.csv"), "--cell", data("cell.json"),
               "--sample", data("sample.json"), "--json"});
  EXPECT_EQ(inspected.exit_code, 0) << inspected.err;
  const fs::path state = dir / "inspection.json";
  std::ofstream(state) << inspected.out;
  const CommandResult printed = run_cli({"scene", "auto", "--state", state.string(), "--sample",
                                         data("sample.json"), "--preset", "quick"});
  EXPECT_EQ(printed.exit_code, 0) << printed.err;
  return parse<v1::Scene>(printed.out);
}

struct Received {
  v1::Comparison comparison;
  Clock::time_point steady_at{};
  Clock::time_point compared_at{};
};

// Waits for compare/<run> (and notes when run/<run>/steady came).
std::optional<Received> wait_for_comparison(bus::EventSubscriber& events,
                                            std::chrono::seconds timeout) {
  Received received;
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    const auto event = events.receive(std::chrono::milliseconds(100));
    if (!event) continue;
    if (event->event.has_run_steady() && event->event.run_steady().steady().has_steady())
      received.steady_at = Clock::now();
    if (event->event.has_comparison()) {
      received.compared_at = Clock::now();
      received.comparison = event->event.comparison();
      return received;
    }
  }
  return std::nullopt;
}

// The comparison the twin library computes from what the database holds.
twin::Comparison recompute(const fs::path& db_path, const v1::Comparison& published) {
  storage::OpenOptions read_only;
  read_only.read_only = true;
  storage::Database db = storage::Database::open(db_path.string(), read_only);
  storage::TwinStore store(db);
  const auto experiment_row = store.steady_state(published.experiment_steady_state_id());
  EXPECT_TRUE(experiment_row);
  auto experiment = twin::steady_point(*experiment_row);
  EXPECT_TRUE(experiment);
  twin::add_experiment_systematic(db, *experiment);
  storage::SteadyStateFilter filter;
  filter.source = "simulation";
  const auto rows = store.steady_states(filter);
  auto simulations = twin::steady_points(rows);
  // No model was pushed to this daemon: it resolves with the shipped one.
  for (auto& simulation : simulations)
    twin::add_simulation_bias(db, accuracy::default_model(), simulation);
  const auto comparison = twin::compare(*experiment, simulations);
  EXPECT_TRUE(comparison);
  return *comparison;
}

void expect_same_numbers(const v1::Comparison& a, const v1::Comparison& b) {
  EXPECT_EQ(a.run_id(), b.run_id());
  EXPECT_EQ(a.simulation_source(), b.simulation_source());
  EXPECT_EQ(a.job_id(), b.job_id());
  EXPECT_DOUBLE_EQ(a.inertial_number(), b.inertial_number());
  EXPECT_DOUBLE_EQ(a.reduced_pressure(), b.reduced_pressure());
  EXPECT_DOUBLE_EQ(a.experiment().mu_eff(), b.experiment().mu_eff());
  EXPECT_DOUBLE_EQ(a.experiment().mu_eff_err(), b.experiment().mu_eff_err());
  EXPECT_DOUBLE_EQ(a.experiment().solid_fraction(), b.experiment().solid_fraction());
  EXPECT_DOUBLE_EQ(a.simulation().mu_eff(), b.simulation().mu_eff());
  EXPECT_DOUBLE_EQ(a.simulation().mu_eff_err(), b.simulation().mu_eff_err());
  EXPECT_DOUBLE_EQ(a.simulation().solid_fraction(), b.simulation().solid_fraction());
  EXPECT_DOUBLE_EQ(a.delta_mu_eff(), b.delta_mu_eff());
  EXPECT_DOUBLE_EQ(a.delta_mu_eff_err(), b.delta_mu_eff_err());
  EXPECT_DOUBLE_EQ(a.delta_solid_fraction(), b.delta_solid_fraction());
  EXPECT_DOUBLE_EQ(a.z_mu_eff(), b.z_mu_eff());
  EXPECT_DOUBLE_EQ(a.z_solid_fraction(), b.z_solid_fraction());
  EXPECT_DOUBLE_EQ(a.experiment().mu_eff_systematic(), b.experiment().mu_eff_systematic());
  EXPECT_DOUBLE_EQ(a.simulation().solid_fraction_systematic(),
                   b.simulation().solid_fraction_systematic());
  EXPECT_EQ(a.dominant_uncertainty_mu_eff(), b.dominant_uncertainty_mu_eff());
  EXPECT_EQ(a.dominant_uncertainty_solid_fraction(), b.dominant_uncertainty_solid_fraction());
}

std::vector<v1::Comparison> stored_comparisons(bus::Client& client, std::uint64_t run_id) {
  v1::Request request;
  request.mutable_list_comparisons()->set_run_id(run_id);
  const v1::Reply reply = client.call(request);
  EXPECT_FALSE(reply.has_error()) << reply.error().message();
  return {reply.list_comparisons().comparisons().begin(),
          reply.list_comparisons().comparisons().end()};
}

TEST(Comparator, QuickSimulationAndReplayedLogGiveTheRecomputedComparisonWithin50ms) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const CommandResult submitted =
      run_cli({"submit", data("wet-quick-i0.0114.json"), "--api", daemon.api()});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::uint64_t job_id = std::stoull(submitted.out);
  const v1::Job job = wait_for_job(client, job_id, is_final, std::chrono::seconds(240));
  ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << daemon.log();

  bus::EventSubscriber events(daemon.events());
  events.subscribe("run/");
  events.subscribe("compare/");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the subscription settles
  const CommandResult acquired = replay(daemon, dir.path());
  ASSERT_EQ(acquired.exit_code, 0) << acquired.err << "\n" << daemon.log();
  const auto received = wait_for_comparison(events, std::chrono::seconds(30));
  ASSERT_TRUE(received) << daemon.log();
  const v1::Comparison& published = received->comparison;
  EXPECT_EQ(published.simulation_source(), "measured");
  EXPECT_EQ(published.job_id(), job_id);
  ASSERT_NE(received->steady_at, Clock::time_point{});
  EXPECT_LT(received->compared_at - received->steady_at, std::chrono::milliseconds(50));

  const auto stored = stored_comparisons(client, published.run_id());
  ASSERT_EQ(stored.size(), 1u);
  expect_same_numbers(stored[0], published);
  EXPECT_EQ(stored[0].comparison_id(), published.comparison_id());
  const v1::Comparison recomputed = twin::to_message(recompute(daemon.db_path(), published));
  expect_same_numbers(recomputed, published);

  // `meniscus compare RUN --json` has the fields the issue names.
  const CommandResult json =
      run_cli({"compare", std::to_string(published.run_id()), "--json", "--api", daemon.api()});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  for (const char* field :
       {"\"block\"", "\"inertial_number\"", "\"reduced_pressure\"", "\"experiment\"",
        "\"simulation\"", "\"mu_eff_err\"", "\"solid_fraction_err\"", "\"delta_mu_eff\"",
        "\"delta_solid_fraction\"", "\"z_mu_eff\"", "\"simulation_source\":\"measured\"",
        "\"job_id\""})
    EXPECT_NE(json.out.find(field), std::string::npos) << field << "\n" << json.out;
  EXPECT_EQ(json.out.front(), '[');
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Comparator, AutoSimulateSubmitsExactlyOneSimulationThenCompares) {
  StartedDaemon started({"--auto-simulate", "quick"});
  auto& [dir, daemon, client] = started;
  bus::EventSubscriber events(daemon.events());
  events.subscribe("compare/");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  const CommandResult acquired = replay(daemon, dir.path());
  ASSERT_EQ(acquired.exit_code, 0) << acquired.err << "\n" << daemon.log();
  // A second replay of the same state while the simulation runs submits nothing more.
  const CommandResult again = replay(daemon, dir.path() / "second");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  auto jobs = client.list_jobs();
  ASSERT_EQ(jobs.size(), 1u) << daemon.log();
  EXPECT_NE(std::find(jobs[0].tags().begin(), jobs[0].tags().end(), "twin-auto"),
            jobs[0].tags().end());
  // `meniscus scene auto` prints the scene the twin submitted for the same state.
  const v1::Scene submitted = client.get_job(jobs[0].id(), true).scene();
  const v1::Scene printed = printed_auto_scene(dir.path());
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(printed, submitted))
      << "printed:\n"
      << printed.DebugString() << "submitted:\n"
      << submitted.DebugString();
  // Cheapest first among auto-simulations: the priority is minus its quoted CPU seconds.
  v1::Request quote;
  *quote.mutable_quote_scene()->mutable_scene() = submitted;
  const double quoted_cpu_s = client.call(quote).quote_scene().quote().predicted_cpu_s();
  EXPECT_LT(jobs[0].priority(), 0);
  EXPECT_EQ(jobs[0].priority(), -static_cast<int>(std::ceil(quoted_cpu_s)));

  const auto received = wait_for_comparison(events, std::chrono::seconds(300));
  ASSERT_TRUE(received) << daemon.log();
  EXPECT_EQ(received->comparison.job_id(), jobs[0].id());
  EXPECT_EQ(received->comparison.simulation_source(), "measured");
  EXPECT_EQ(client.list_jobs().size(), 1u);
  const v1::Comparison recomputed =
      twin::to_message(recompute(daemon.db_path(), received->comparison));
  expect_same_numbers(recomputed, received->comparison);
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Comparator, SteadyStateQueriesFilterBySourceAndState) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const CommandResult acquired = replay(daemon, dir.path());
  ASSERT_EQ(acquired.exit_code, 0) << acquired.err;
  v1::Request request;
  auto& list = *request.mutable_list_steady_states();
  list.set_source("experiment");
  list.set_min_inertial_number(0.005);
  list.set_max_inertial_number(0.02);
  list.set_liquid_content(0.03);
  list.set_material("polystyrene");
  v1::Reply reply = client.call(request);
  ASSERT_FALSE(reply.has_error()) << reply.error().message();
  ASSERT_EQ(reply.list_steady_states().steady_states_size(), 1);
  EXPECT_NEAR(reply.list_steady_states().steady_states(0).values().reduced_pressure(), 4.84, 0.01);
  list.set_min_reduced_pressure(10);
  reply = client.call(request);
  EXPECT_EQ(reply.list_steady_states().steady_states_size(), 0);
  list.clear_min_reduced_pressure();
  list.set_source("simulation");
  reply = client.call(request);
  EXPECT_EQ(reply.list_steady_states().steady_states_size(), 0);
  list.set_source("neither");
  reply = client.call(request);
  ASSERT_TRUE(reply.has_error());
  EXPECT_EQ(reply.error().field(), "source");
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing
