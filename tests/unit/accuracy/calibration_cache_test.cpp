// The machine's calibration cache: where it lives, that it round-trips, and that a calibration of
// another machine (a shared home directory) is ignored with a note rather than used.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

accuracy::EnvironmentLookup environment_of(std::map<std::string, std::string> variables) {
  return [variables = std::move(variables)](const char* name) -> const char* {
    const auto found = variables.find(name);
    return found == variables.end() ? nullptr : found->second.c_str();
  };
}

TEST(CalibrationCachePath, ExplicitFileThenXdgCacheThenHome) {
  EXPECT_EQ(
      accuracy::calibration_cache_path(environment_of(
          {{"MENISCUS_CALIBRATION", "/srv/c.json"}, {"XDG_CACHE_HOME", "/x"}, {"HOME", "/h"}})),
      fs::path("/srv/c.json"));
  EXPECT_EQ(
      accuracy::calibration_cache_path(environment_of({{"XDG_CACHE_HOME", "/x"}, {"HOME", "/h"}})),
      fs::path("/x/meniscus/calibration.json"));
  EXPECT_EQ(accuracy::calibration_cache_path(environment_of(
                {{"MENISCUS_CALIBRATION", ""}, {"XDG_CACHE_HOME", ""}, {"HOME", "/h"}})),
            fs::path("/h/.cache/meniscus/calibration.json"));
}

// A folder of each test's own, removed afterwards.
struct ScratchFolder {
  fs::path path =
      fs::temp_directory_path() / ("meniscus-calibration-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ScratchFolder() { fs::remove_all(path); }
  ~ScratchFolder() { fs::remove_all(path); }
};

v1::CostCalibration calibration_here() {
  const auto machine = accuracy::this_machine();
  v1::CostCalibration c;
  c.set_machine(machine.machine);
  c.set_cpu_model(machine.cpu_model);
  c.set_measured_unix_s(1'800'000'000);
  c.set_cpu_s_per_particle_step(3e-7);
  c.set_capillary_cost_factor(2.5);
  c.set_viscous_bridge_cost_factor(1.25);
  c.set_rolling_resistance_cost_factor(1.5);
  return c;
}

TEST(CalibrationCache, SavedCalibrationLoadsBackOnThisMachine) {
  const ScratchFolder dir;
  const fs::path path = dir.path / "nested" / "calibration.json";  // the folder is created
  const auto saved = calibration_here();
  accuracy::save_cached_calibration(path, saved);
  const auto cached = accuracy::load_cached_calibration(path, accuracy::this_machine());
  ASSERT_TRUE(cached.calibration.has_value()) << cached.note;
  EXPECT_EQ(cached.calibration->SerializeAsString(), saved.SerializeAsString());
  EXPECT_TRUE(cached.note.empty());

  const auto priced = accuracy::pricing_model(accuracy::default_model(), cached);
  EXPECT_EQ(priced.model.cpu_s_per_particle_step(), 3e-7);
  EXPECT_EQ(priced.calibration, accuracy::describe(saved));
}

TEST(CalibrationCache, MissingFileMeansShippedCoefficients) {
  const ScratchFolder dir;
  const auto cached =
      accuracy::load_cached_calibration(dir.path / "none.json", accuracy::this_machine());
  EXPECT_FALSE(cached.calibration.has_value());
  EXPECT_NE(cached.note.find("no calibration cached at"), std::string::npos);
  const auto shipped = accuracy::default_model();
  const auto priced = accuracy::pricing_model(shipped, cached);
  EXPECT_EQ(priced.model.SerializeAsString(), shipped.SerializeAsString());
  EXPECT_EQ(priced.calibration, accuracy::kShippedCoefficients);
}

TEST(CalibrationCache, CalibrationOfAnotherMachineIsIgnoredWithANote) {
  const ScratchFolder dir;
  const fs::path path = dir.path / "calibration.json";
  auto other = calibration_here();
  other.set_machine("elsewhere");
  accuracy::save_cached_calibration(path, other);
  const auto cached = accuracy::load_cached_calibration(path, accuracy::this_machine());
  EXPECT_FALSE(cached.calibration.has_value());
  EXPECT_NE(cached.note.find("measured on elsewhere"), std::string::npos) << cached.note;
  EXPECT_NE(cached.note.find("ignored"), std::string::npos) << cached.note;
}

TEST(CalibrationCache, BrokenFileIsAnErrorNamingIt) {
  const ScratchFolder dir;
  fs::create_directories(dir.path);
  const fs::path path = dir.path / "calibration.json";
  std::ofstream(path) << "{\"cpuSPerParticleStep\": -1}";
  try {
    accuracy::load_cached_calibration(path, accuracy::this_machine());
    FAIL() << "a broken cache must not be taken for a calibration";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), path.string());
  }
}

}  // namespace
}  // namespace meniscus
