#include "meniscus/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace meniscus {

namespace {

// Writes all of TEXT to the open file and syncs it; false (errno set) at the first failure. A
// full disk or a lost network share may only show at fsync or close, hence both are checked.
bool write_all_and_sync(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(fd, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return ::fsync(fd) == 0;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           std::filesystem::perms permissions) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  const auto mode = static_cast<mode_t>(permissions);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (fd < 0) throw FileWriteError(path, std::system_category().message(errno));
  // A temporary that a crash left behind keeps its old permissions through O_CREAT: narrow them
  // (never widen: the umask has had its say on a new file).
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && (info.st_mode & 07777 & ~mode) != 0 &&
      ::fchmod(fd, info.st_mode & mode & 07777) != 0) {
    const int saved = errno;
    ::close(fd);
    throw FileWriteError(path, std::system_category().message(saved));
  }
  bool written = write_all_and_sync(fd, text);
  int saved_errno = errno;
  if (::close(fd) != 0 && written) {
    written = false;
    saved_errno = errno;
  }
  std::error_code error;
  if (written) std::filesystem::rename(temporary, path, error);
  if (!written || error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw FileWriteError(path,
                         written ? error.message() : std::system_category().message(saved_errno));
  }
}

std::optional<std::string> read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + path.string());
  return bytes.str();
}

}  // namespace meniscus
