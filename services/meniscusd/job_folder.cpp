#include "job_folder.hpp"

#include <stdexcept>

#include "meniscus/common/atomic_file.hpp"

namespace meniscus::daemon {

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

void JobFolder::write(const char* name, std::string_view bytes) const {
  write_file_atomically(file(name), bytes);
}

void JobFolder::write(const char* name, const google::protobuf::Message& message) const {
  write_file_atomically(file(name), message.SerializeAsString());
}

std::optional<std::string> JobFolder::read(const char* name) const {
  return read_whole_file(file(name));
}

std::runtime_error JobFolder::unreadable(const char* name, const std::string& type) const {
  return std::runtime_error(file(name).string() + " is not a readable " + type);
}

}  // namespace meniscus::daemon
