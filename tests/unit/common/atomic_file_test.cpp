#include "meniscus/common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

}  // namespace
}  // namespace meniscus
