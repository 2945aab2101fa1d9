// `meniscus scene auto` without a daemon: the auto-simulation scene for a state given by numbers
// or by a block of `meniscus inspect --json`, and errors that name the option at fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../daemon/daemon_harness.hpp"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::testing {
namespace {

namespace fs = std::filesystem;

std::string data(const char* name) {
  return (fs::path(MENISCUS_TEST_DATA_DIR) / name).string();
}

CommandResult scene_auto(std::vector<std::string> options) {
  std::vector<std::string> args{"scene", "auto", "--sample", data("sample.json")};
  args.insert(args.end(), options.begin(), options.end());
  return run_cli(args);
}

TEST(SceneAuto, TheStateByNumbersIsTheScenesShear) {
  const CommandResult wet = scene_auto({"--inertial-number", "0.02", "--reduced-pressure", "4.8"});
  ASSERT_EQ(wet.exit_code, 0) << wet.err;
  const auto wet_scene = parse<v1::Scene>(wet.out);
  EXPECT_DOUBLE_EQ(wet_scene.shear().inertial_number(), 0.02);
  EXPECT_DOUBLE_EQ(wet_scene.shear().reduced_pressure(), 4.8);
  EXPECT_TRUE(wet_scene.effects().has_capillary());
  EXPECT_EQ(wet_scene.grains().count(), 400u);  // the quick preset

  const CommandResult dry = scene_auto(
      {"--inertial-number", "0.1", "--normal-stress", "626", "--dry", "--preset", "standard"});
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  const auto dry_scene = parse<v1::Scene>(dry.out);
  EXPECT_DOUBLE_EQ(dry_scene.shear().normal_stress_pa(), 626);
  EXPECT_FALSE(dry_scene.shear().has_reduced_pressure());
  EXPECT_FALSE(dry_scene.effects().has_capillary());
  EXPECT_EQ(dry_scene.grains().count(), 1000u);  // the standard preset
}

TEST(SceneAuto, AnInspectedBlockGivesItsStateAtAnotherInertialNumber) {
  TempDir dir;
  const CommandResult inspected =
      run_cli({"inspect", data("annular-one-step-i0.0114.csv"), "--cell", data("cell.json"),
               "--sample", data("sample.json"), "--json"});
  ASSERT_EQ(inspected.exit_code, 0) << inspected.err;
  const auto inspection = parse<v1::Inspection>(inspected.out);
  ASSERT_EQ(inspection.blocks_size(), 1);
  const v1::SteadyState& steady = inspection.blocks(0).steady();
  const fs::path state = dir.path() / "inspection.json";
  std::ofstream(state) << inspected.out;

  const CommandResult printed =
      scene_auto({"--state", state.string(), "--block", inspection.blocks(0).name(),
                  "--inertial-number", "0.05"});
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  const auto scene = parse<v1::Scene>(printed.out);
  EXPECT_DOUBLE_EQ(scene.shear().inertial_number(), 0.05);
  EXPECT_DOUBLE_EQ(scene.shear().reduced_pressure(), steady.reduced_pressure());

  const CommandResult dry = scene_auto({"--state", state.string(), "--dry"});
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  const auto dry_scene = parse<v1::Scene>(dry.out);
  EXPECT_DOUBLE_EQ(dry_scene.shear().inertial_number(), steady.inertial_number());
  EXPECT_DOUBLE_EQ(dry_scene.shear().normal_stress_pa(), steady.normal_stress_pa());
  EXPECT_FALSE(dry_scene.effects().has_capillary());

  const CommandResult no_block = scene_auto({"--state", state.string(), "--block", "nope"});
  EXPECT_EQ(no_block.exit_code, 2);
  EXPECT_NE(no_block.err.find("--block"), std::string::npos) << no_block.err;
}

TEST(SceneAuto, ErrorsNameTheOption) {
  const struct {
    std::vector<std::string> options;
    const char* named;
  } cases[] = {
      {{"--inertial-number", "-1", "--reduced-pressure", "4"}, "--inertial-number"},
      {{"--inertial-number", "0.01", "--reduced-pressure", "0"}, "--reduced-pressure"},
      {{"--inertial-number", "0.01", "--reduced-pressure", "4", "--preset", "fast"}, "--preset"},
      {{"--inertial-number", "0.01", "--reduced-pressure", "4", "--dry"}, "--normal-stress"},
      {{"--reduced-pressure", "4"}, "--inertial-number"},
      {{"--state", "/nonexistent/inspection.json"}, "/nonexistent/inspection.json"},
  };
  for (const auto& c : cases) {
    const CommandResult result = scene_auto(c.options);
    EXPECT_EQ(result.exit_code, 2) << c.named;
    EXPECT_NE(result.err.find(c.named), std::string::npos) << c.named << ": " << result.err;
  }
}

}  // namespace
}  // namespace meniscus::testing
