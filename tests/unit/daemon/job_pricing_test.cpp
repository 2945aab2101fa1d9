// A job's cost model on the daemon: the model and calibration fixed at submission plan every run
// of the job however the machine's calibration moved since; the time limit prices that
// configuration with the calibration as it is now; a finished job refines only the coefficient
// of its own effects, against the prediction for the strain it ran.
#include <gtest/gtest.h>

#include <cmath>

#include "job_pricing.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/calibrate.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/calibration_store.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::daemon {
namespace {

// A machine `slowdown` times slower than the shipped coefficients, evenly for every effect.
v1::CostCalibration slower_machine(double slowdown) {
  const auto shipped = accuracy::default_model();
  v1::CostCalibration c;
  c.set_machine("lab-pc");
  c.set_cpu_model("a test processor");
  c.set_cpu_s_per_particle_step(shipped.cpu_s_per_particle_step() * slowdown);
  c.set_capillary_cost_factor(shipped.capillary_cost_factor());
  c.set_viscous_bridge_cost_factor(shipped.viscous_bridge_cost_factor());
  c.set_rolling_resistance_cost_factor(shipped.rolling_resistance_cost_factor());
  return c;
}

v1::Scene benchmark_scene(const std::string& label) {
  for (const auto& s : runner::calibration_scenes())
    if (s.label == label) return s.scene;
  ADD_FAILURE() << "no benchmark scene " << label;
  return {};
}

// examples/scenes/dry-accuracy.json with a loose target.
v1::Scene targeted_scene() {
  v1::Scene scene =
      scene::load_scene_file(std::string(MENISCUS_EXAMPLES_DIR) + "/scenes/dry-accuracy.json");
  scene.mutable_accuracy()->set_mu_eff_abs(0.03);
  return scene;
}

// What the job reported: `cpu_ratio` times the calibration's prediction for its scene.
v1::Summary finished(const v1::Scene& scene, const v1::CostCalibration& calibration,
                     double cpu_ratio) {
  const auto model = accuracy::calibrated(accuracy::default_model(), calibration);
  v1::Summary s;
  s.set_particles(scene.grains().count());
  s.set_strain(scene.run().strain());
  s.set_cpu_s(cpu_ratio * accuracy::predict(scene, model).cpu_s);
  return s;
}

// Jobs stored as a submit stores them, read back.
class StoredJobPricing : public ::testing::Test {
 protected:
  // A job priced with the calibration given as JSON ("": none).
  v1::Job stored_job(const std::string& cost_calibration_json) {
    storage::NewJob job;
    job.request_id = "job " + std::to_string(++stored_);
    job.scene_json = "{}";
    job.cost_calibration_json = cost_calibration_json;
    storage::JobStore jobs(db_);
    return *jobs.find_job(jobs.insert_job(job).job_id);
  }

  storage::testing::TempDatabase temp_;
  storage::Database db_ = storage::open_and_migrate(temp_.path());
  int stored_ = 0;
};

TEST_F(StoredJobPricing, TheCalibrationFixedAtSubmissionPlansEveryRunOfTheJob) {
  const v1::Job job = stored_job(proto::to_json(slower_machine(3)));
  storage::CalibrationStore(db_).save(slower_machine(10));  // the machine's calibration moved

  const auto model = submitted_model(db_, job);
  const auto at_submission = accuracy::calibrated(accuracy::default_model(), slower_machine(3));
  EXPECT_DOUBLE_EQ(model.cpu_s_per_particle_step(), at_submission.cpu_s_per_particle_step());
  const v1::Scene scene = targeted_scene();
  EXPECT_EQ(concrete_scene(scene, model).DebugString(),
            accuracy::resolve_accuracy(scene, at_submission).scene.DebugString());
}

TEST_F(StoredJobPricing, AJobWithoutACalibrationRunsWithTheUncalibratedModel) {
  v1::Job job = stored_job("");
  EXPECT_EQ(submitted_model(db_, job).DebugString(), accuracy::default_model().DebugString());
  job.set_accuracy_model_id(7);
  job.set_accuracy_model("model 7 (gone)");
  EXPECT_THROW(submitted_model(db_, job), JobModelMissing);
}

TEST(JobPricing, TheTimeLimitPricesTheConfigurationWithTheCalibrationOfNow) {
  const auto submitted = accuracy::calibrated(accuracy::default_model(), slower_machine(3));
  const v1::Scene fixed = benchmark_scene("dry");
  const double at_submission = accuracy::predict(fixed, submitted).cpu_s;
  EXPECT_DOUBLE_EQ(predicted_job_cpu_s(fixed, submitted, std::nullopt), at_submission);
  EXPECT_NEAR(predicted_job_cpu_s(fixed, submitted, slower_machine(6)), 2 * at_submission,
              1e-12 * at_submission);
  // A target keeps the configuration it was resolved with; only its price moves.
  const v1::Scene targeted = targeted_scene();
  const v1::Scene resolved = accuracy::resolve_accuracy(targeted, submitted).scene;
  EXPECT_NEAR(predicted_job_cpu_s(targeted, submitted, slower_machine(6)),
              2 * accuracy::predict(resolved, submitted).cpu_s,
              1e-12 * accuracy::predict(resolved, submitted).cpu_s);
}

TEST(JobPricing, AFinishedJobRefinesOnlyTheCoefficientOfItsEffects) {
  const v1::CostCalibration before = slower_machine(2);
  const auto shipped = accuracy::default_model();

  v1::CostCalibration dry = before;
  const v1::Scene dry_scene = benchmark_scene("dry");
  refine_with_job(dry, dry_scene, shipped, finished(dry_scene, before, 4));
  // The first job weighs as much as the benchmark: half of its ratio in log space.
  EXPECT_NEAR(dry.cpu_s_per_particle_step(), before.cpu_s_per_particle_step() * 2, 1e-12 * 2);
  EXPECT_DOUBLE_EQ(dry.capillary_cost_factor(), before.capillary_cost_factor());
  EXPECT_EQ(dry.jobs_folded_in(), 1u);

  v1::CostCalibration wet = before;
  const v1::Scene wet_scene = benchmark_scene("capillary");
  refine_with_job(wet, wet_scene, shipped, finished(wet_scene, before, 0.25));
  EXPECT_DOUBLE_EQ(wet.cpu_s_per_particle_step(), before.cpu_s_per_particle_step());
  EXPECT_NEAR(wet.capillary_cost_factor(), before.capillary_cost_factor() / 2,
              1e-12 * before.capillary_cost_factor());
}

TEST(JobPricing, AJobThatRanLongerIsComparedWithThePredictionForItsStrain) {
  const v1::CostCalibration before = slower_machine(2);
  const v1::Scene scene = benchmark_scene("dry");
  v1::Scene extended = scene;
  extended.mutable_run()->set_strain(3 * scene.run().strain());
  v1::CostCalibration c = before;
  // Exactly what the calibration predicts for the strain it ran: nothing moves.
  refine_with_job(c, scene, accuracy::default_model(), finished(extended, before, 1));
  EXPECT_NEAR(c.cpu_s_per_particle_step(), before.cpu_s_per_particle_step(),
              1e-12 * before.cpu_s_per_particle_step());
  EXPECT_EQ(c.jobs_folded_in(), 1u);
}

}  // namespace
}  // namespace meniscus::daemon
