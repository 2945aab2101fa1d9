#pragma once
// The folder of one job on the spool (`--spool`, on a cluster a filesystem the daemon and the
// compute nodes share): what the daemon hands the worker and what the worker hands back
// (executor.proto says why files). Every file is written whole (write_file_atomically), so the
// other side sees the previous version or the new one, never a half-written file.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "meniscus/v1/bus.pb.h"
#include "meniscus/v1/executor.pb.h"

namespace meniscus::daemon {

class JobFolder {
 public:
  JobFolder(const std::filesystem::path& spool, std::uint64_t job_id);
  // A folder named directly (the worker is given its folder, not the spool).
  explicit JobFolder(std::filesystem::path folder) : folder_(std::move(folder)) {}

  const std::filesystem::path& path() const { return folder_; }
  std::filesystem::path file(const char* name) const { return folder_ / name; }

  // Creates the folder (and the spool) if needed; throws std::runtime_error naming the path.
  void create() const;
  // Removes the folder and what it holds (the job's result is stored in the database by then).
  void remove() const;

  void write_request(const v1::WorkerRequest& request) const;
  v1::WorkerRequest read_request() const;  // throws naming the file

  void write_progress(const v1::JobProgress& progress) const;
  std::optional<v1::JobProgress> read_progress() const;  // nullopt: none yet

  void write_checkpoint(const std::string& bytes) const;
  std::optional<std::string> read_checkpoint() const;

  void write_outcome(const v1::WorkerOutcome& outcome) const;
  std::optional<v1::WorkerOutcome> read_outcome() const;

  void write_batch_script(const std::string& script) const;

 private:
  std::filesystem::path folder_;
};

}  // namespace meniscus::daemon
