// The daemon's calibration of its machine, with the benchmark replaced by a stand-in: measured in
// the background while quotes say so, stored under the machine's key, used as stored without
// measuring again, reported when it fails, stopped with the daemon, skipped with --calibrate off,
// and refined by a finished job.
#include <gtest/gtest.h>

#include <cstdlib>
#include <future>
#include <thread>

#include "machine_calibration.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/runner/calibrate.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/calibration_store.hpp"
#include "meniscus/storage/job_store.hpp"
#include "temp_database.hpp"

namespace meniscus::daemon {
namespace {

using namespace std::chrono_literals;

v1::CostCalibration measured_on(const std::string& machine) {
  const auto shipped = accuracy::default_model();
  v1::CostCalibration c;
  c.set_machine(machine);
  c.set_cpu_model(accuracy::this_machine().cpu_model);
  c.set_measured_unix_s(1'800'000'000);
  c.set_cpu_s_per_particle_step(2 * shipped.cpu_s_per_particle_step());
  c.set_capillary_cost_factor(shipped.capillary_cost_factor());
  c.set_viscous_bridge_cost_factor(shipped.viscous_bridge_cost_factor());
  c.set_rolling_resistance_cost_factor(shipped.rolling_resistance_cost_factor());
  c.set_benchmark_cpu_s(12);
  return c;
}

CalibrationMeasurement never_measured() {
  return [](const std::function<bool()>&) -> v1::CostCalibration {
    ADD_FAILURE() << "measured although it should not be";
    throw std::runtime_error("not expected");
  };
}

// Until `ready` holds or a few seconds passed.
template <class Ready>
bool eventually(Ready ready) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!ready() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  return ready();
}

class MachineCalibrationTest : public ::testing::Test {
 protected:
  // No cached calibration of this host: the labels below are the shipped coefficients'.
  void SetUp() override { setenv("MENISCUS_CALIBRATION", "/nonexistent/calibration.json", 1); }
  DaemonConfig config_with(const std::string& executor) {
    DaemonConfig config;
    config.db_path = temp_.path();
    config.executor = executor;
    config.slurm.partition = "debug";
    return config;
  }
  std::optional<v1::CostCalibration> stored(const std::string& machine) {
    return writer_.run(
        [&](storage::Database& db) { return storage::CalibrationStore(db).find(machine); });
  }

  storage::testing::TempDatabase temp_;
  storage::Writer writer_{temp_.path()};
  const std::string host_ = accuracy::this_machine().machine;
};

TEST_F(MachineCalibrationTest, MeasuredInTheBackgroundWhileQuotesSaySo) {
  const DaemonConfig config = config_with("local");
  std::promise<void> release;
  auto released = release.get_future().share();
  MachineCalibration calibration(config, writer_, [&](const std::function<bool()>&) {
    released.wait();
    return measured_on(host_);
  });
  calibration.start();
  EXPECT_EQ(calibration.machine(), host_);
  const CalibrationInUse measuring = calibration.in_use();
  EXPECT_FALSE(measuring.calibration.has_value());
  EXPECT_EQ(measuring.label,
            "shipped coefficients (meniscusd is measuring the calibration of " + host_ + ")");
  release.set_value();
  ASSERT_TRUE(eventually([&] { return calibration.in_use().calibration.has_value(); }));
  EXPECT_EQ(calibration.in_use().label, accuracy::describe(measured_on(host_)));
  ASSERT_TRUE(stored(host_).has_value());
}

TEST_F(MachineCalibrationTest, APartitionsCalibrationIsKeptUnderItsSlurmName) {
  const DaemonConfig config = config_with("slurm");
  MachineCalibration calibration(
      config, writer_, [](const std::function<bool()>&) { return measured_on("node-7"); });
  calibration.start();
  EXPECT_EQ(calibration.machine(), "slurm:debug");
  ASSERT_TRUE(eventually([&] { return stored("slurm:debug").has_value(); }));
  EXPECT_EQ(stored("slurm:debug")->machine(), "slurm:debug");
  EXPECT_FALSE(stored("node-7").has_value());
}

TEST_F(MachineCalibrationTest, AStoredCalibrationIsUsedWithoutMeasuringAgain) {
  writer_.run(
      [&](storage::Database& db) { storage::CalibrationStore(db).save(measured_on(host_)); });
  const DaemonConfig config = config_with("local");
  MachineCalibration calibration(config, writer_, never_measured());
  calibration.start();
  EXPECT_EQ(calibration.in_use().label, accuracy::describe(measured_on(host_)));
}

TEST_F(MachineCalibrationTest, AFailedMeasurementIsNamedInTheQuotes) {
  const DaemonConfig config = config_with("local");
  MachineCalibration calibration(config, writer_,
                                 [](const std::function<bool()>&) -> v1::CostCalibration {
                                   throw std::runtime_error("no such partition");
                                 });
  calibration.start();
  const std::string failed =
      "shipped coefficients (measuring the calibration of " + host_ + " failed: no such partition)";
  EXPECT_TRUE(eventually([&] { return calibration.in_use().label == failed; }))
      << calibration.in_use().label;
}

TEST_F(MachineCalibrationTest, StoppingTheDaemonStopsTheMeasurement) {
  const DaemonConfig config = config_with("local");
  MachineCalibration calibration(config, writer_,
                                 [](const std::function<bool()>& stop) -> v1::CostCalibration {
                                   while (!stop()) std::this_thread::sleep_for(1ms);
                                   throw runner::CalibrationStopped();
                                 });
  calibration.start();
  calibration.stop();
  EXPECT_FALSE(stored(host_).has_value());
}

TEST_F(MachineCalibrationTest, CalibrateOffMeasuresNothing) {
  DaemonConfig config = config_with("local");
  config.calibrate = "off";
  MachineCalibration calibration(config, writer_, never_measured());
  calibration.start();
  EXPECT_EQ(calibration.in_use().label,
            "shipped coefficients (no calibration of " + host_ + " stored, and --calibrate off)");
}

TEST_F(MachineCalibrationTest, AFinishedJobRefinesTheStoredCalibration) {
  writer_.run(
      [&](storage::Database& db) { storage::CalibrationStore(db).save(measured_on(host_)); });
  const v1::Scene scene = runner::calibration_scenes().front().scene;  // dry
  storage::NewJob job;
  job.request_id = "dry";
  job.scene_json = scene::scene_to_json(scene);
  const auto job_id = writer_.run(
      [&](storage::Database& db) { return storage::JobStore(db).insert_job(job).job_id; });
  const DaemonConfig config = config_with("local");
  MachineCalibration calibration(config, writer_, never_measured());
  calibration.start();

  v1::Summary summary;
  summary.set_particles(scene.grains().count());
  summary.set_strain(scene.run().strain());
  summary.set_cpu_s(4 * accuracy::predict(scene, accuracy::calibrated(accuracy::default_model(),
                                                                      measured_on(host_)))
                            .cpu_s);
  calibration.fold_in(job_id, summary);
  const auto refined = stored(host_);
  ASSERT_TRUE(refined.has_value());
  EXPECT_EQ(refined->jobs_folded_in(), 1u);
  EXPECT_NEAR(refined->cpu_s_per_particle_step(), 2 * measured_on(host_).cpu_s_per_particle_step(),
              1e-9 * refined->cpu_s_per_particle_step());
  EXPECT_EQ(calibration.in_use().label, accuracy::describe(*refined));
  EXPECT_NE(calibration.in_use().label.find("refined by 1 jobs"), std::string::npos);
}

}  // namespace
}  // namespace meniscus::daemon
