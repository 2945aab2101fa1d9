// Cost calibrations in the database: one per machine, replaced by the next save; each job keeps
// the calibration it was priced with; a file from before the table existed opens with its jobs.
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "meniscus/proto/json.hpp"
#include "meniscus/storage/calibration_store.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "old_database.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

using google::protobuf::util::MessageDifferencer;

v1::CostCalibration calibration_of(const std::string& machine, double cpu_s_per_particle_step) {
  v1::CostCalibration c;
  c.set_machine(machine);
  c.set_cpu_model("AMD EPYC 7B13");
  c.set_measured_unix_s(1'800'000'000);
  c.set_cpu_s_per_particle_step(cpu_s_per_particle_step);
  c.set_capillary_cost_factor(1.8);
  c.set_viscous_bridge_cost_factor(1.1);
  c.set_rolling_resistance_cost_factor(1.05);
  c.set_benchmark_cpu_s(14.5);
  return c;
}

NewJob new_job(const std::string& request_id) {
  NewJob job;
  job.request_id = request_id;
  job.client = "tester";
  job.name = request_id;
  job.scene_json = "{}";
  job.particles = 400;
  job.target_strain = 1;
  return job;
}

TEST(CalibrationStore, OnePerMachineReplacedByTheNextSave) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  CalibrationStore store(db);
  EXPECT_FALSE(store.find("lab-pc").has_value());
  store.save(calibration_of("lab-pc", 2e-7));
  store.save(calibration_of("slurm:debug", 3e-7));
  v1::CostCalibration refined = calibration_of("lab-pc", 2.2e-7);
  refined.set_jobs_folded_in(1);
  store.save(refined);
  const auto lab = store.find("lab-pc");
  ASSERT_TRUE(lab.has_value());
  EXPECT_TRUE(MessageDifferencer::Equals(*lab, refined)) << lab->DebugString();
  const auto partition = store.find("slurm:debug");
  ASSERT_TRUE(partition.has_value());
  EXPECT_DOUBLE_EQ(partition->cpu_s_per_particle_step(), 3e-7);
}

TEST(CalibrationStore, AJobKeepsTheCalibrationItWasPricedWith) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  JobStore jobs(db);
  CalibrationStore store(db);
  const v1::CostCalibration at_submission = calibration_of("lab-pc", 2e-7);
  NewJob priced = new_job("priced");
  priced.cost_calibration_json = proto::to_json(at_submission);
  const std::uint64_t priced_id = jobs.insert_job(priced).job_id;
  const std::uint64_t shipped_id = jobs.insert_job(new_job("shipped")).job_id;
  store.save(calibration_of("lab-pc", 9e-7));  // the machine's calibration moves on

  const auto fixed = store.of_job(priced_id);
  ASSERT_TRUE(fixed.has_value());
  EXPECT_TRUE(MessageDifferencer::Equals(*fixed, at_submission)) << fixed->DebugString();
  EXPECT_FALSE(store.of_job(shipped_id).has_value());
  EXPECT_FALSE(store.of_job(shipped_id + 100).has_value());
}

TEST(CalibrationStore, AFileFromBeforeTheCalibrationsOpensWithItsJobs) {
  testing::TempDatabase temp;
  testing::write_old_database(temp.path(), 4, "running");  // accuracy models, no calibrations
  Database db = Database::open(temp.path());
  EXPECT_EQ(migrate(db), 4);
  EXPECT_EQ(schema_version(db), latest_schema_version());
  ASSERT_TRUE(JobStore(db).find_job(1).has_value());
  CalibrationStore store(db);
  EXPECT_FALSE(store.of_job(1).has_value());  // it resumes with the coefficients it started with
  EXPECT_FALSE(store.find("lab-pc").has_value());
  store.save(calibration_of("lab-pc", 2e-7));
  EXPECT_TRUE(store.find("lab-pc").has_value());
}

}  // namespace
}  // namespace meniscus::storage
