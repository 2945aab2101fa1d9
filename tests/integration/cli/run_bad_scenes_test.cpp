// `meniscus run` on bad scenes, as the user sees it: exit code 2 and a message that names the
// file, the field or the line and column, at once (no step run, no hang), and nothing written.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace meniscus::cli_test {
namespace {

void expect_refused_at_once(const Outcome& o, const std::string& words) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find(words), std::string::npos) << o.err;
  EXPECT_LT(o.seconds, 20.0) << "refused only after a long time";
  EXPECT_EQ(o.err.find("wrote"), std::string::npos) << o.err;
}

Outcome run_with(const v1::Scene& scene, const TempFolder& dir, const std::string& flags = "") {
  const auto path = write_scene(dir.path(), "scene.json", scene);
  return run_meniscus(quoted(path) + " --quiet --out out " + flags, dir.path());
}

TEST(RunBadScenes, TrailingCommaIsRefusedWithLineAndColumn) {
  TempFolder dir;
  std::ofstream(dir.path() / "comma.json")
      << "{\n  \"name\": \"x\",\n  \"run\": {\"strain\": 1},\n}\n";
  const Outcome o = run_meniscus("comma.json --quiet", dir.path());
  expect_refused_at_once(o,
                         "meniscus run: bad scene: comma.json: not valid JSON: parse error at "
                         "line 4, column 1");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(RunBadScenes, ADirectoryIsRefusedAsOne) {
  TempFolder dir;
  std::filesystem::create_directories(dir.path() / "scenes");
  expect_refused_at_once(run_meniscus("scenes --quiet", dir.path()),
                         "scenes: is a directory, not a scene file");
}

TEST(RunBadScenes, AMissingSceneCannotBeOpened) {
  TempFolder dir;
  expect_refused_at_once(run_meniscus("none.json --quiet", dir.path()),
                         "none.json: cannot open the scene file");
}

TEST(RunBadScenes, MeaninglessValuesNameTheirField) {
  struct Case {
    const char* label;
    void (*edit)(v1::Scene&);
    const char* field;
  };
  const Case cases[] = {
      {"diameter 1e300", [](v1::Scene& s) { s.mutable_grains()->set_diameter_m(1e300); },
       "grains.diameter_m"},
      {"diameter 1e-300", [](v1::Scene& s) { s.mutable_grains()->set_diameter_m(1e-300); },
       "grains.diameter_m"},
      {"density 1e300", [](v1::Scene& s) { s.mutable_grains()->set_density_kg_m3(1e300); },
       "grains.density_kg_m3"},
      {"normal stress 1e300", [](v1::Scene& s) { s.mutable_shear()->set_normal_stress_pa(1e300); },
       "shear.normal_stress_pa"},
      {"Young modulus 1e300 without stiffness_level",
       [](v1::Scene& s) {
         s.mutable_material()->clear_stiffness_level();
         s.mutable_material()->set_young_modulus_pa(1e300);
       },
       "material.young_modulus_pa"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    TempFolder dir;
    v1::Scene scene = small_dry_scene();
    c.edit(scene);
    expect_refused_at_once(run_with(scene, dir), std::string("bad scene: ") + c.field + ":");
  }
}

// 1e-12 s: ~1e10 steps, once run forever; 1e-30 s: ~1e28 steps, once counted as a negative
// number by the daemon.
TEST(RunBadScenes, TinyTimestepsAreOverTheStepLimit) {
  for (const char* step : {"1e-12", "1e-30"}) {
    SCOPED_TRACE(step);
    TempFolder dir;
    v1::Scene scene = small_dry_scene();
    scene.mutable_run()->clear_timestep_fraction();
    scene.mutable_run()->set_timestep_s(std::stod(step));
    const Outcome o = run_with(scene, dir);
    expect_refused_at_once(o, "meniscus run: refused: max_steps: the sheared run needs about ");
    EXPECT_NE(o.err.find("over the limit max_steps = 2000000000 (--max-steps raises it)"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(o.err.find("-9223372036854775808"), std::string::npos) << o.err;
  }
}

TEST(RunBadScenes, MaxStepsIsTheCallersLimit) {
  TempFolder dir;
  const Outcome o = run_with(small_dry_scene(), dir, "--max-steps 100");
  expect_refused_at_once(o, "over the limit max_steps = 100 (--max-steps raises it)");
  // Not wrapped round to 2^64 - 5 (CLI11 alone does), nor clipped to 2^64 - 1.
  for (const char* bad : {"-5", "0", "1e30", "99999999999999999999"}) {
    SCOPED_TRACE(bad);
    expect_refused_at_once(run_with(small_dry_scene(), dir, std::string("--max-steps ") + bad),
                           "--max-steps: must be a whole number from 1 to 2^64 - 1");
  }
}

// A scene's name is free text; escape codes in it reach summary.json and stdout as JSON escapes.
TEST(RunBadScenes, EscapeCodesInTheNameNeverReachTheTerminal) {
  TempFolder dir;
  v1::Scene scene = small_dry_scene();
  scene.set_name("\x1b[2J\x1b[31mred\nforged");
  scene.mutable_run()->set_strain(0.02);
  scene.mutable_run()->set_sample_every_strain(0.01);
  const Outcome o = run_with(scene, dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(o.err.find('\x1b'), std::string::npos);
  EXPECT_NE(o.out.find(R"("scene_name": "\u001b[2J\u001b[31mred\nforged")"), std::string::npos)
      << o.out;
}

}  // namespace
}  // namespace meniscus::cli_test
