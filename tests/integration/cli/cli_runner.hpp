#pragma once
// Runs `meniscus run` as a user would and keeps what the user sees: the exit code, stdout and
// stderr, and how long it took.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "meniscus/v1/scene.pb.h"

namespace meniscus::cli_test {

struct Outcome {
  int exit_code = -1;  // -1: killed (by the 120 s guard) or not run
  std::string out;
  std::string err;
  double seconds = 0;
};

// `meniscus run ARGS` with a 120 s guard, so a hang fails the test instead of stalling it.
Outcome run_meniscus(const std::string& args, const std::filesystem::path& work_dir);
// `meniscus COMMAND_AND_ARGS` (any subcommand) with the same guard.
Outcome run_meniscus_command(const std::string& command_and_args,
                             const std::filesystem::path& work_dir);

// A fresh folder for each test (mkdtemp), removed after it.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// A scene written as JSON into `dir`; returns its path.
std::filesystem::path write_scene(const std::filesystem::path& dir, const std::string& name,
                                  const v1::Scene& scene);
// tests/data/scenes/small-dry.json: 150 grains, strain 0.3, a second or two.
v1::Scene small_dry_scene();
std::string quoted(const std::filesystem::path& path);

}  // namespace meniscus::cli_test
