#include "cli_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "meniscus/scene/scene_io.hpp"

namespace meniscus::cli_test {

namespace {
std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

std::string quoted(const std::filesystem::path& path) {
  std::string text(1, '\'');
  text += path.string();
  text += '\'';
  return text;
}

Outcome run_meniscus(const std::string& args, const std::filesystem::path& work_dir) {
  return run_meniscus_command("run " + args, work_dir);
}

Outcome run_meniscus_command(const std::string& command_and_args,
                             const std::filesystem::path& work_dir) {
  const auto out = work_dir / "stdout.txt";
  const auto err = work_dir / "stderr.txt";
  const std::string command = "cd " + quoted(work_dir) + " && timeout -s KILL 120 " +
                              MENISCUS_CLI_PATH + " " + command_and_args + " > " + quoted(out) +
                              " 2> " + quoted(err);
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  Outcome outcome;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) != 137) outcome.exit_code = WEXITSTATUS(status);
  outcome.out = read_text(out);
  outcome.err = read_text(err);
  return outcome;
}

void CliTest::SetUp() {
  std::string pattern = (std::filesystem::temp_directory_path() / "meniscus-cli-XXXXXX").string();
  ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
  dir_ = pattern;
}

void CliTest::TearDown() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::filesystem::path write_scene(const std::filesystem::path& dir, const std::string& name,
                                  const v1::Scene& scene) {
  const auto path = dir / name;
  std::ofstream(path) << scene::scene_to_json(scene);
  return path;
}

v1::Scene small_dry_scene() {
  return scene::load_scene_file(CLI_TEST_SCENES_DIR "/small-dry.json");
}

}  // namespace meniscus::cli_test
