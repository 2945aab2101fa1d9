#include "meniscus/common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "support/small_tmpfs.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("meniscus-atomic-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
  }

  fs::path dir_;
};

TEST_F(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  const fs::path path = dir_ / "study.csv";
  write_file_atomically(path, "a,b\r\n1,2\n");
  EXPECT_EQ(read(path), "a,b\r\n1,2\n");
  EXPECT_FALSE(fs::exists(dir_ / "study.csv.tmp"));
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  const fs::path path = dir_ / "summary.json";
  write_file_atomically(path, "a much longer first version\n");
  write_file_atomically(path, "second\n");
  EXPECT_EQ(read(path), "second\n");
}

TEST_F(AtomicFile, FailureThrowsAndKeepsThePreviousFile) {
  const fs::path missing_dir = dir_ / "no-such-folder" / "file.csv";
  EXPECT_THROW(write_file_atomically(missing_dir, "x"), std::runtime_error);
  // A directory in the way of the rename: the old contents stay, the temporary goes.
  const fs::path blocked = dir_ / "blocked";
  fs::create_directories(blocked / "inside");
  EXPECT_THROW(write_file_atomically(blocked, "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(blocked));
  EXPECT_FALSE(fs::exists(dir_ / "blocked.tmp"));
  try {
    write_file_atomically(missing_dir, "x");
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + missing_dir.string());
  }
}

// A full disk (the temporary is /dev/full): an error naming the file and the reason, and no file
// left behind, never an empty one.
TEST_F(AtomicFile, FullDiskIsAnErrorWithThePathAndTheReason) {
  const fs::path path = dir_ / "summary.json";
  fs::create_symlink("/dev/full", dir_ / "summary.json.tmp");
  try {
    write_file_atomically(path, "{}\n");
    ADD_FAILURE() << "the write to a full disk succeeded";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path.string());
    EXPECT_EQ(e.reason(), std::system_category().message(ENOSPC));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir_ / "summary.json.tmp"));
}

// A real filesystem that fills up while the file is written: the previous version stays whole.
TEST_F(AtomicFile, FilesystemFullKeepsThePreviousFile) {
  const test_support::SmallTmpfs disk(dir_ / "disk", "size=64k");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  const fs::path path = disk.path() / "timeseries.csv";
  write_file_atomically(path, "previous\n");
  EXPECT_THROW(write_file_atomically(path, std::string(1 << 20, 'x')), FileWriteError);
  EXPECT_EQ(read(path), "previous\n");
  EXPECT_FALSE(fs::exists(disk.path() / "timeseries.csv.tmp"));
}

TEST_F(AtomicFile, ReadOnlyFilesystemIsAnError) {
  const test_support::SmallTmpfs disk(dir_ / "disk", "ro,size=64k");
  if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  try {
    write_file_atomically(disk.path() / "summary.json", "{}\n");
    ADD_FAILURE() << "the write to a read-only filesystem succeeded";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.reason(), std::system_category().message(EROFS));
  }
}

}  // namespace
}  // namespace meniscus

namespace meniscus {
namespace {

// A secret written over a temporary that a crash left readable by all is still private.
TEST(AtomicFilePermissions, AStaleTemporaryCannotWidenASecretFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("meniscus-perm-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / "client.key";
  std::ofstream(dir / "client.key.tmp") << "stale";
  fs::permissions(dir / "client.key.tmp", fs::perms(0644));
  write_file_atomically(path, "secret", fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace meniscus
