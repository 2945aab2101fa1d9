#pragma once
// A database file in a fresh temporary directory, removed with it.
#include <filesystem>
#include <random>
#include <string>

namespace meniscus::storage::testing {

class TempDatabase {
 public:
  TempDatabase() {
    std::random_device random;
    dir_ = std::filesystem::temp_directory_path() /
           ("meniscus-storage-test-" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(dir_);
  }
  ~TempDatabase() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  TempDatabase(const TempDatabase&) = delete;
  TempDatabase& operator=(const TempDatabase&) = delete;

  std::string path() const { return (dir_ / "test.db").string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace meniscus::storage::testing
