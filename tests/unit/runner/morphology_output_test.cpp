// output.morphology: the liquid's clusters at every sample and their steady-window average in the
// summary, without touching the trajectory; refused for a dry scene; kept across a checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "meniscus/runner/output.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "support/input_error.hpp"

namespace meniscus {
namespace {

v1::Scene scene_file(const char* name, bool morphology) {
  v1::Scene scene = scene::load_scene_file(std::string(RUNNER_TEST_SCENES_DIR "/") + name);
  if (morphology) scene.mutable_output()->set_morphology(true);
  return scene;
}

const runner::RunResult& wet_with_morphology() {
  static const runner::RunResult result = runner::run_scene(scene_file("small-wet.json", true), {});
  return result;
}

TEST(MorphologyOutput, TheSummaryAveragesTheClustersOverTheSteadyWindow) {
  const runner::RunResult& r = wet_with_morphology();
  ASSERT_EQ(r.summary.status(), "ok");
  ASSERT_TRUE(r.summary.has_morphology());
  const v1::SimulatedMorphology& m = r.summary.morphology();
  EXPECT_EQ(m.samples(), r.summary.steady_samples());
  ASSERT_EQ(m.classes_size(), 8);
  EXPECT_EQ(m.classes(0).name(), "bridge");
  EXPECT_EQ(m.classes(0).beads(), 2);
  EXPECT_EQ(m.classes(0).contacts(), 1);
  double frequencies = 0;
  for (const auto& c : m.classes()) frequencies += c.frequency();
  EXPECT_NEAR(frequencies, 1, 1e-12);
  EXPECT_GT(m.classes(0).count(), 0);
  // The same bonded pairs as the engine's own count (2 bridges / N, the same samples).
  EXPECT_NEAR(m.bridges_per_grain(), r.summary.bridges_per_particle(), 1e-12);
  double grains = 0;
  for (const double f : m.bridges_per_grain_distribution()) grains += f;
  EXPECT_NEAR(grains, 1, 1e-12);
  // Every bridge holds the scene's volume (physics.md section 3).
  EXPECT_GT(m.liquid_volume_per_bridge_m3(), 0);
  EXPECT_GE(m.merged_liquid_fraction(), 0);
  EXPECT_LE(m.merged_liquid_fraction(), 1);
  EXPECT_EQ(r.morphology_series.size(), r.series.size());
}

TEST(MorphologyOutput, AskingForItLeavesTheTrajectoryAsItIs) {
  const runner::RunResult without = runner::run_scene(scene_file("small-wet.json", false), {});
  const runner::RunResult& with = wet_with_morphology();
  EXPECT_FALSE(without.summary.has_morphology());
  EXPECT_TRUE(without.morphology_series.empty());
  ASSERT_EQ(without.series.size(), with.series.size());
  for (std::size_t i = 0; i < with.series.size(); ++i) {
    EXPECT_EQ(without.series[i].mu_eff, with.series[i].mu_eff) << "row " << i;
    EXPECT_EQ(without.series[i].solid_fraction, with.series[i].solid_fraction) << "row " << i;
  }
}

TEST(MorphologyOutput, ADrySceneHasNoLiquidToAnalyse) {
  const auto run_dry = [] { (void)runner::run_scene(scene_file("small-dry.json", true), {}); };
  EXPECT_EQ(test_support::field_of_error(run_dry), "output.morphology");
  EXPECT_NE(test_support::error_text(run_dry).find("needs effects.capillary"), std::string::npos);
}

TEST(MorphologyOutput, AResumedRunKeepsTheSamplesBeforeItsCheckpoint) {
  std::optional<std::string> saved;
  runner::RunOptions stop;
  stop.stop_after_steps = 300;
  stop.on_checkpoint = [&](const std::string& bytes) { saved = bytes; };
  (void)runner::run_scene(scene_file("small-wet.json", true), stop);
  ASSERT_TRUE(saved);
  runner::RunOptions resume;
  resume.resume_from = *saved;
  const runner::RunResult resumed = runner::run_scene(scene_file("small-wet.json", true), resume);
  EXPECT_EQ(resumed.summary.morphology().SerializeAsString(),
            wet_with_morphology().summary.morphology().SerializeAsString());
}

TEST(MorphologyOutput, TheCsvHasOneRowPerSampleAndTwoColumnsPerClass) {
  std::ostringstream csv;
  runner::write_morphology_csv(csv, wet_with_morphology().morphology_series);
  const std::string text = csv.str();
  EXPECT_EQ(
      text.rfind("strain,bridges_per_grain,liquid_volume_per_bridge_m3,merged_liquid_fraction,"
                 "bridge_count,bridge_frequency,open_trimer_count",
                 0),
      0u)
      << text.substr(0, 200);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            wet_with_morphology().morphology_series.size() + 1);
}

}  // namespace
}  // namespace meniscus
