#include "job_folder.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "meniscus/common/atomic_file.hpp"

namespace meniscus::daemon {
namespace {

constexpr const char* kRequest = "request.pb";
constexpr const char* kProgress = "progress.pb";
constexpr const char* kCheckpoint = "checkpoint.bin";
constexpr const char* kOutcome = "outcome.pb";
constexpr const char* kScript = "job.sh";

std::optional<std::string> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + path.string());
  return bytes.str();
}

template <class Message>
std::optional<Message> read_message(const std::filesystem::path& path) {
  const auto bytes = read_bytes(path);
  if (!bytes) return std::nullopt;
  Message message;
  if (!message.ParseFromString(*bytes))
    throw std::runtime_error(path.string() + " is not a readable " +
                             std::string(Message::descriptor()->name()));
  return message;
}

void write_message(const std::filesystem::path& path, const google::protobuf::Message& message) {
  write_file_atomically(path, message.SerializeAsString());
}

}  // namespace

JobFolder::JobFolder(const std::filesystem::path& spool, std::uint64_t job_id)
    : folder_(spool / ("job-" + std::to_string(job_id))) {}

void JobFolder::create() const {
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error) throw std::runtime_error("cannot create " + folder_.string() + ": " + error.message());
}

void JobFolder::remove() const {
  std::error_code error;
  std::filesystem::remove_all(folder_, error);
  if (error) throw std::runtime_error("cannot remove " + folder_.string() + ": " + error.message());
}

void JobFolder::write_request(const v1::WorkerRequest& request) const {
  write_message(file(kRequest), request);
}

v1::WorkerRequest JobFolder::read_request() const {
  auto request = read_message<v1::WorkerRequest>(file(kRequest));
  if (!request) throw std::runtime_error("no job request at " + file(kRequest).string());
  return std::move(*request);
}

void JobFolder::write_progress(const v1::JobProgress& progress) const {
  write_message(file(kProgress), progress);
}

std::optional<v1::JobProgress> JobFolder::read_progress() const {
  return read_message<v1::JobProgress>(file(kProgress));
}

void JobFolder::write_checkpoint(const std::string& bytes) const {
  write_file_atomically(file(kCheckpoint), bytes);
}

std::optional<std::string> JobFolder::read_checkpoint() const {
  return read_bytes(file(kCheckpoint));
}

void JobFolder::write_outcome(const v1::WorkerOutcome& outcome) const {
  write_message(file(kOutcome), outcome);
}

std::optional<v1::WorkerOutcome> JobFolder::read_outcome() const {
  return read_message<v1::WorkerOutcome>(file(kOutcome));
}

void JobFolder::write_batch_script(const std::string& script) const {
  write_file_atomically(file(kScript), script);
}

}  // namespace meniscus::daemon
