#include "database_lock.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "meniscus/common/printable.hpp"

namespace meniscus::daemon {
namespace {

std::string holder_of(int fd) {
  std::string text(512, '\0');
  const ssize_t read = ::pread(fd, text.data(), text.size(), 0);
  text.resize(read > 0 ? static_cast<std::size_t>(read) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  for (char& c : text) c = c == '\n' ? ',' : c;
  return text.empty() ? "a daemon that has not written its pid yet" : printable(text);
}

}  // namespace

DatabaseLock::DatabaseLock(const std::string& db_path, const std::string& api_endpoint) {
  const std::string path = lock_path(db_path);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot open the lock file " + path + ": " +
                             std::system_category().message(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? holder_of(fd_) : "";
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw std::runtime_error("the database " + db_path + " is in use by another meniscusd (" +
                               holder + "): one daemon per database, so that no job runs twice");
    }
    throw std::runtime_error("cannot lock " + path + ": " + std::system_category().message(error));
  }
  const std::string text = "pid " + std::to_string(::getpid()) + "\napi " + api_endpoint + "\n";
  // For the message a second daemon gets; the lock itself is the flock, valid either way.
  const bool recorded = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) ==
                                                        static_cast<ssize_t>(text.size());
  if (!recorded) spdlog::warn("cannot write our pid into {}", path);
}

DatabaseLock::~DatabaseLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock; the next daemon rewrites the file
}

}  // namespace meniscus::daemon
