// Simulation steady states and comparisons through the twin's store.
#include "meniscus/storage/twin_store.hpp"

#include <gtest/gtest.h>

#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

class TwinStoreTest : public ::testing::Test {
 protected:
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  TwinStore store{db};

  std::uint64_t done_job(double inertial_number, std::optional<double> p_star) {
    NewJob job;
    job.request_id = "r" + std::to_string(++jobs_);
    job.client = "test";
    job.scene_json = R"({"name": "wet"})";
    const auto id = JobStore(db).insert_job(job).job_id;
    v1::Summary summary;
    summary.set_status("ok");
    summary.set_mu_eff(0.31);
    summary.set_mu_eff_err(0.004);
    summary.set_solid_fraction(0.6);
    summary.set_solid_fraction_err(0.002);
    summary.set_inertial_number(inertial_number);
    if (p_star) summary.set_reduced_pressure(*p_star);
    JobStore(db).store_result(id, summary, {});
    store.insert_simulation_steady_state(id, summary);
    return id;
  }
  int jobs_ = 0;
};

TEST_F(TwinStoreTest, SimulationSteadyStatesAreFilteredAndCarryTheScene) {
  const auto a = done_job(0.01, 4.8);
  done_job(0.1, 4.8);
  done_job(0.01, std::nullopt);
  SteadyStateFilter filter;
  filter.source = "simulation";
  EXPECT_EQ(store.steady_states(filter).size(), 3u);
  filter.max_inertial_number = 0.05;
  EXPECT_EQ(store.steady_states(filter).size(), 2u);
  filter.min_reduced_pressure = 4;
  const auto rows = store.steady_states(filter);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].job_id, a);
  EXPECT_EQ(rows[0].material_json, R"({"name": "wet"})");
  EXPECT_DOUBLE_EQ(rows[0].mu_eff_err, 0.004);
  ASSERT_TRUE(rows[0].reduced_pressure);
  // One steady state per job.
  v1::Summary again;
  EXPECT_EQ(store.insert_simulation_steady_state(a, again), rows[0].steady_state_id);
  filter.source = "experiment";
  EXPECT_TRUE(store.steady_states(filter).empty());
}

TEST_F(TwinStoreTest, ComparisonRoundTripsWithItsId) {
  const auto job = done_job(0.01, 4.8);
  const auto sim = store.steady_states({})[0];
  db.execute_script(
      "INSERT INTO experiment_runs (run_id, started_unix_ms) VALUES (5, 0);"
      "INSERT INTO steady_states (steady_state_id, source, run_id, mu_eff, detected_unix_ms) "
      "VALUES (40, 'experiment', 5, 0.3, 0);");
  v1::Comparison c;
  c.set_run_id(5);
  c.set_block("5");
  c.set_experiment_steady_state_id(40);
  c.set_simulation_steady_state_id(sim.steady_state_id);
  c.set_job_id(job);
  c.set_simulation_source("measured");
  c.set_delta_mu_eff(0.01);
  c.set_z_mu_eff(1.5);
  c.mutable_simulation()->set_mu_eff(0.31);
  const auto id = store.insert_comparison(c);
  const auto stored = store.comparisons(5);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].comparison_id(), id);
  EXPECT_EQ(stored[0].z_mu_eff(), 1.5);
  EXPECT_GT(stored[0].compared_unix_ms(), 0);
  EXPECT_TRUE(store.comparisons(6).empty());
  Statement row = db.prepare("SELECT z_mu_eff, simulation_source FROM comparisons");
  ASSERT_TRUE(row.step());
  EXPECT_EQ(row.column_double(0), 1.5);
  EXPECT_EQ(row.column_text(1), "measured");
}

}  // namespace
}  // namespace meniscus::storage
