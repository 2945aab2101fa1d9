// Cost calibration: the calibrated model reproduces the benchmark's measured CPU times, finished
// jobs refine only their own coefficient, and the stored form is checked like a model file.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/runner/calibrate.hpp"

namespace meniscus {
namespace {

v1::CostCalibration calibration_of(const std::vector<double>& measured) {
  return runner::calibration_from_measurements(accuracy::default_model(),
                                               runner::calibration_scenes(), measured);
}

TEST(CostCalibration, CalibratedModelPredictsEachBenchmarkRun) {
  // Made-up CPU times of a machine slower than the shipped one, and unevenly so per effect.
  const std::vector<double> measured = {3.1, 9.7, 10.9, 8.2};
  const auto calibration = calibration_of(measured);
  const auto model = accuracy::calibrated(accuracy::default_model(), calibration);
  const auto scenes = runner::calibration_scenes();
  ASSERT_EQ(scenes.size(), measured.size());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    EXPECT_NEAR(accuracy::predict(scenes[i].scene, model).cpu_s, measured[i], 1e-12 * measured[i])
        << scenes[i].label;
  }
  EXPECT_DOUBLE_EQ(calibration.benchmark_cpu_s(), 3.1 + 9.7 + 10.9 + 8.2);
  EXPECT_TRUE(accuracy::measured_on(calibration, accuracy::this_machine()));
}

TEST(CostCalibration, CalibrationKeepsTheErrorTerms) {
  const auto reference = accuracy::default_model();
  const auto model = accuracy::calibrated(reference, calibration_of({1, 3, 4, 2}));
  EXPECT_EQ(model.mu_eff().SerializeAsString(), reference.mu_eff().SerializeAsString());
  EXPECT_EQ(model.margin(), reference.margin());
  EXPECT_NE(model.source().find("calibrated on"), std::string::npos);
}

TEST(CostCalibration, AJobRefinesOnlyItsOwnCoefficientInLogSpace) {
  v1::CostCalibration c = calibration_of({1, 3, 4, 2});
  const v1::CostCalibration before = c;
  // First job: weight 1/2 (the benchmark counts as one observation), so a ratio of 4 doubles.
  accuracy::fold_in_job(c, {.capillary = true}, 4.0, 1.0);
  EXPECT_NEAR(c.capillary_cost_factor(), 2.0 * before.capillary_cost_factor(), 1e-12);
  EXPECT_EQ(c.cpu_s_per_particle_step(), before.cpu_s_per_particle_step());
  EXPECT_EQ(c.rolling_resistance_cost_factor(), before.rolling_resistance_cost_factor());
  EXPECT_EQ(c.jobs_folded_in(), 1u);
  // Viscous and rolling jobs speak about their own factor, dry ones about the base cost.
  accuracy::fold_in_job(c, {.capillary = true, .viscous_bridge = true}, 1.0, 1.0);
  EXPECT_EQ(c.viscous_bridge_cost_factor(), before.viscous_bridge_cost_factor());
  accuracy::fold_in_job(c, {.rolling_resistance = true}, 8.0, 1.0);  // weight 1/4
  EXPECT_NEAR(c.rolling_resistance_cost_factor(),
              std::pow(8.0, 0.25) * before.rolling_resistance_cost_factor(), 1e-12);
  accuracy::fold_in_job(c, {}, 0.5, 1.0);  // weight 1/5
  EXPECT_NEAR(c.cpu_s_per_particle_step(), std::pow(0.5, 0.2) * before.cpu_s_per_particle_step(),
              1e-20);
}

TEST(CostCalibration, WeightSettlesAtOneTenthAndBadRatiosAreIgnored) {
  v1::CostCalibration c = calibration_of({1, 3, 4, 2});
  c.set_jobs_folded_in(50);
  const double base = c.cpu_s_per_particle_step();
  accuracy::fold_in_job(c, {}, 2.0, 1.0);
  EXPECT_NEAR(c.cpu_s_per_particle_step(), std::pow(2.0, 0.1) * base, 1e-20);
  const v1::CostCalibration settled = c;
  accuracy::fold_in_job(c, {}, 1.0, 0.0);
  accuracy::fold_in_job(c, {}, std::nan(""), 1.0);
  accuracy::fold_in_job(c, {}, -1.0, 1.0);
  EXPECT_EQ(c.SerializeAsString(), settled.SerializeAsString());
}

TEST(CostCalibration, JsonRoundTripAndRefusals) {
  const v1::CostCalibration c = calibration_of({1, 3, 4, 2});
  const auto back = accuracy::calibration_from_json(accuracy::calibration_to_json(c), "cache");
  EXPECT_EQ(back.SerializeAsString(), c.SerializeAsString());
  try {
    accuracy::calibration_from_json(R"({"machine": "x", "cpu_speed": 3})", "cache.json");
    FAIL() << "an unknown field was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cpu_speed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cache.json"), std::string::npos) << e.what();
  }
  v1::CostCalibration zero = c;
  zero.set_capillary_cost_factor(0);
  EXPECT_THROW(accuracy::calibration_from_json(accuracy::calibration_to_json(zero), "cache"),
               InputError);
}

}  // namespace
}  // namespace meniscus
