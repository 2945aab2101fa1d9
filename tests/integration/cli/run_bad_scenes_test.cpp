// `meniscus run` on bad scenes, as the user sees it: exit code 2 and a message that names the
// file, the field or the line and column, at once (no step run, no hang), and nothing written.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "support/meaningless_values.hpp"

namespace meniscus::cli_test {
namespace {

using RunBadScenes = CliTest;

void expect_refused_at_once(const Outcome& o, const std::string& words) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find(words), std::string::npos) << o.err;
  EXPECT_LT(o.seconds, 20.0) << "refused only after a long time";
  EXPECT_EQ(o.err.find("wrote"), std::string::npos) << o.err;
}

Outcome run_with(const v1::Scene& scene, const std::filesystem::path& dir,
                 const std::string& flags = "") {
  const auto path = write_scene(dir, "scene.json", scene);
  return run_meniscus(quoted(path) + " --quiet --out out " + flags, dir);
}

TEST_F(RunBadScenes, TrailingCommaIsRefusedWithLineAndColumn) {
  std::ofstream(dir() / "comma.json") << "{\n  \"name\": \"x\",\n  \"run\": {\"strain\": 1},\n}\n";
  const Outcome o = run_meniscus("comma.json --quiet", dir());
  expect_refused_at_once(o,
                         "meniscus run: bad scene: comma.json: not valid JSON: parse error at "
                         "line 4, column 1");
  EXPECT_FALSE(std::filesystem::exists(dir() / "out"));
}

TEST_F(RunBadScenes, ADirectoryIsRefusedAsOne) {
  std::filesystem::create_directories(dir() / "scenes");
  expect_refused_at_once(run_meniscus("scenes --quiet", dir()),
                         "scenes: is a directory, not a scene file");
}

TEST_F(RunBadScenes, AMissingSceneCannotBeOpened) {
  expect_refused_at_once(run_meniscus("none.json --quiet", dir()),
                         "none.json: cannot open the scene file");
}

TEST_F(RunBadScenes, MeaninglessValuesNameTheirField) {
  for (const test_support::MeaninglessValue& value : test_support::kMeaninglessValues) {
    SCOPED_TRACE(value.label);
    expect_refused_at_once(run_with(test_support::scene_with(value), dir()),
                           std::string("bad scene: ") + value.field + ":");
  }
}

// 1e-12 s: ~1e10 steps, once run forever; 1e-30 s: ~1e28 steps, once counted as a negative
// number by the daemon.
TEST_F(RunBadScenes, TinyTimestepsAreOverTheStepLimit) {
  for (const char* step : {"1e-12", "1e-30"}) {
    SCOPED_TRACE(step);
    v1::Scene scene = small_dry_scene();
    scene.mutable_run()->clear_timestep_fraction();
    scene.mutable_run()->set_timestep_s(std::stod(step));
    const Outcome o = run_with(scene, dir());
    expect_refused_at_once(o, "meniscus run: refused: max_steps: the sheared run needs about ");
    EXPECT_NE(o.err.find("over the limit max_steps = 2000000000 (--max-steps raises it)"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(o.err.find("-9223372036854775808"), std::string::npos) << o.err;
  }
}

TEST_F(RunBadScenes, MaxStepsIsTheCallersLimit) {
  const Outcome o = run_with(small_dry_scene(), dir(), "--max-steps 100");
  expect_refused_at_once(o, "over the limit max_steps = 100 (--max-steps raises it)");
  // Not wrapped round to 2^64 - 5 (CLI11 alone does), nor clipped to 2^64 - 1.
  for (const char* bad : {"-5", "0", "1e30", "99999999999999999999"}) {
    SCOPED_TRACE(bad);
    expect_refused_at_once(run_with(small_dry_scene(), dir(), std::string("--max-steps ") + bad),
                           "--max-steps: must be a whole number from 1 to 2^64 - 1");
  }
}

// A scene's name is free text; escape codes in it reach summary.json and stdout as JSON escapes.
TEST_F(RunBadScenes, EscapeCodesInTheNameNeverReachTheTerminal) {
  v1::Scene scene = small_dry_scene();
  scene.set_name("\x1b[2J\x1b[31mred\nforged");
  scene.mutable_run()->set_strain(0.02);
  scene.mutable_run()->set_sample_every_strain(0.01);
  const Outcome o = run_with(scene, dir());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(o.err.find('\x1b'), std::string::npos);
  EXPECT_NE(o.out.find(R"("scene_name": "\u001b[2J\u001b[31mred\nforged")"), std::string::npos)
      << o.out;
}

}  // namespace
}  // namespace meniscus::cli_test
