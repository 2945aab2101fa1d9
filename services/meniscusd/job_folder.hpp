#pragma once
// The folder of one job on the spool (`--spool`, on a cluster a filesystem the daemon and the
// compute nodes share): what the daemon hands the worker and what the worker hands back
// (executor.proto says why files). Every file is written whole (write_file_atomically), so the
// other side sees the previous version or the new one, never a half-written file.
#include <google/protobuf/message.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace meniscus::daemon {

class JobFolder {
 public:
  // The files, and who writes each.
  static constexpr const char* kRequest = "request.pb";         // daemon: v1::WorkerRequest
  static constexpr const char* kBatchScript = "job.sh";         // daemon: what sbatch runs
  static constexpr const char* kSlurmId = "slurm.id";           // daemon: the Slurm job's id
  static constexpr const char* kProgress = "progress.pb";       // worker: v1::JobProgress
  static constexpr const char* kCheckpoint = "checkpoint.bin";  // worker: the run's state
  static constexpr const char* kOutcome = "outcome.pb";         // worker: v1::WorkerOutcome
  // worker --calibrate: v1::CostCalibration as JSON (slurm_calibration.hpp)
  static constexpr const char* kCalibration = "calibration.json";

  JobFolder(const std::filesystem::path& spool, std::uint64_t job_id);
  // A folder named directly (the worker is given its folder, not the spool).
  explicit JobFolder(std::filesystem::path folder) : folder_(std::move(folder)) {}

  const std::filesystem::path& path() const { return folder_; }
  std::filesystem::path file(const char* name) const { return folder_ / name; }

  // Creates the folder (and the spool) if needed; throws std::runtime_error naming the path.
  void create() const;
  // Removes the folder and what it holds (the job's result is stored in the database by then).
  void remove() const;

  // Throw std::runtime_error naming the file when it cannot be written or read.
  void write(const char* name, std::string_view bytes) const;
  void write(const char* name, const google::protobuf::Message& message) const;
  std::optional<std::string> read(const char* name) const;  // nullopt: not there (yet)
  template <class Message>
  std::optional<Message> read_message(const char* name) const {
    const auto bytes = read(name);
    if (!bytes) return std::nullopt;
    Message message;
    if (!message.ParseFromString(*bytes)) throw unreadable(name, Message::descriptor()->name());
    return message;
  }

 private:
  std::runtime_error unreadable(const char* name, const std::string& type) const;
  std::filesystem::path folder_;
};

}  // namespace meniscus::daemon
