// `meniscus run --out DIR`: the folder is made and proven writable before the simulation, so an
// unwritable one costs nothing; a write that fails after it (a full disk) is an error with the
// path and exit code 1, never "wrote" over empty files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "support/small_tmpfs.hpp"

namespace meniscus::cli_test {
namespace {

using RunOutputs = CliTest;

namespace fs = std::filesystem;

// A scene that would run for minutes: refusing it quickly shows the check came first.
v1::Scene long_scene() {
  v1::Scene scene = small_dry_scene();
  scene.mutable_run()->set_strain(200);
  return scene;
}

Outcome run_into(const fs::path& dir, const v1::Scene& scene, const fs::path& out) {
  const auto path = write_scene(dir, "scene.json", scene);
  return run_meniscus(quoted(path) + " --quiet --out " + quoted(out), dir);
}

void expect_refused_before_running(const Outcome& o, const std::string& words) {
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(words), std::string::npos) << o.err;
  EXPECT_LT(o.seconds, 20.0) << "refused only after running";
  EXPECT_EQ(o.err.find("wrote"), std::string::npos) << o.err;
}

TEST_F(RunOutputs, MissingFoldersAreMadeAndTheFilesWritten) {
  const fs::path out = dir() / "a" / "b" / "out";
  const Outcome o = run_into(dir(), small_dry_scene(), out);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("wrote " + (out / "summary.json").string()), std::string::npos) << o.err;
  EXPECT_GT(fs::file_size(out / "summary.json"), 100u);
  EXPECT_GT(fs::file_size(out / "timeseries.csv"), 100u);
  // Nothing else: no write probe, no temporary.
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 2);
}

TEST_F(RunOutputs, AFileInThePlaceOfTheFolderIsRefused) {
  const fs::path out = dir() / "out";
  std::ofstream(out) << "keep me\n";
  expect_refused_before_running(
      run_into(dir(), long_scene(), out),
      "meniscus run: cannot write " + out.string() + ": it exists and is not a folder");
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "keep me");
}

TEST_F(RunOutputs, AFileInThePlaceOfAParentIsRefused) {
  std::ofstream(dir() / "parent") << "a file\n";
  expect_refused_before_running(run_into(dir(), long_scene(), dir() / "parent" / "out"),
                                "cannot create the folder: Not a directory");
}

TEST_F(RunOutputs, AReadOnlyFilesystemIsRefused) {
  const test_support::SmallTmpfs disk(dir() / "ro", "ro,size=64k");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  expect_refused_before_running(
      run_into(dir(), long_scene(), disk.path()),
      "meniscus run: cannot write " + disk.path().string() + ": Read-only file system");
  expect_refused_before_running(run_into(dir(), long_scene(), disk.path() / "out"),
                                "cannot create the folder: Read-only file system");
}

TEST_F(RunOutputs, AFullDiskIsRefusedBeforeRunning) {
  const test_support::SmallTmpfs disk(dir() / "full", "size=64k");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  disk.fill();
  expect_refused_before_running(
      run_into(dir(), long_scene(), disk.path()),
      "meniscus run: cannot write " + disk.path().string() + ": No space left on device");
}

// Room for the write check and summary.json, not for timeseries.csv (300 rows, ~50 kB).
TEST_F(RunOutputs, ADiskThatFillsUpIsAnErrorWithThePathNeverWrote) {
  const test_support::SmallTmpfs disk(dir() / "small", "size=64k");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  std::ofstream(disk.path() / "filler", std::ios::binary) << std::string(52 * 1024, 'x');
  v1::Scene scene = small_dry_scene();
  scene.mutable_run()->set_sample_every_strain(0.001);
  const Outcome o = run_into(dir(), scene, disk.path());
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find("meniscus run: cannot write " + (disk.path() / "timeseries.csv").string() +
                       ": No space left on device"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("wrote"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(disk.path() / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(disk.path() / "summary.json"));
  EXPECT_FALSE(fs::exists(disk.path() / "timeseries.csv.tmp"));
}

}  // namespace
}  // namespace meniscus::cli_test
