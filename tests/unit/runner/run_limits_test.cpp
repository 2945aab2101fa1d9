// The runner refuses, before any step, a scene over the caller's step limit (`meniscus run
// --max-steps`), and without a limit a scene whose steps no counter holds: a time step of 1e-30 s
// once hung the preparation.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "support/input_error.hpp"

namespace meniscus {
namespace {

v1::Scene small_scene() {
  return scene::load_scene_file(RUNNER_TEST_SCENES_DIR "/small-dry.json");
}

std::string run_error(const v1::Scene& scene, const runner::RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const auto error = test_support::input_error_of([&] { (void)runner::run_scene(scene, options); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0)
      << "refused only after running";
  if (!error) return "no error";
  EXPECT_EQ(error->field(), "max_steps");
  return error->what();
}

TEST(RunLimits, ASceneOverTheCallersLimitIsRefusedBeforeAnyStep) {
  runner::RunOptions options;
  options.max_steps = 1000;
  const std::string error = run_error(small_scene(), options);
  EXPECT_NE(error.find("max_steps: the sheared run needs about "), std::string::npos) << error;
  EXPECT_NE(error.find("over the limit max_steps = 1000"), std::string::npos) << error;
}

TEST(RunLimits, AnUncountableRunIsRefusedWithoutALimit) {
  v1::Scene scene = small_scene();
  scene.mutable_run()->clear_timestep_fraction();
  scene.mutable_run()->set_timestep_s(1e-30);
  const std::string error = run_error(scene, {});
  EXPECT_NE(error.find("steps"), std::string::npos) << error;
  EXPECT_NE(error.find("e+2"), std::string::npos) << error;  // ~1e27: no overflow
}

TEST(RunLimits, ASceneWithinTheLimitRuns) {
  runner::RunOptions options;
  options.max_steps = 100'000'000;
  options.stop_after_steps = 10;
  EXPECT_EQ(runner::run_scene(small_scene(), options).summary.status(), "suspended");
}

}  // namespace
}  // namespace meniscus
