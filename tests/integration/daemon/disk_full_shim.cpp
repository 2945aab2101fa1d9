// Fault injection for the disk-full tests, loaded into meniscusd with LD_PRELOAD: while the file
// named by MENISCUS_TEST_DISK_FULL_FLAG exists, every write to a file whose path contains
// MENISCUS_TEST_DISK_FULL_MATCH fails with ENOSPC, as on a full filesystem (SQLite then reports
// SQLITE_FULL). It needs no privilege, unlike mounting a small filesystem.
#include <dlfcn.h>
#include <limits.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

bool disk_is_full_for(int fd) {
  const char* flag = std::getenv("MENISCUS_TEST_DISK_FULL_FLAG");
  const char* match = std::getenv("MENISCUS_TEST_DISK_FULL_MATCH");
  if (flag == nullptr || match == nullptr) return false;
  struct stat info {};
  if (stat(flag, &info) != 0) return false;
  char link[64];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  char path[PATH_MAX];
  const ssize_t length = readlink(link, path, sizeof path - 1);
  if (length <= 0) return false;
  path[length] = '\0';
  return std::strstr(path, match) != nullptr;
}

template <class Function>
Function next(const char* name) {
  return reinterpret_cast<Function>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buffer, size_t count) {
  static const auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
  if (disk_is_full_for(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buffer, count);
}

ssize_t pwrite(int fd, const void* buffer, size_t count, off_t offset) {
  static const auto real = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  if (disk_is_full_for(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buffer, count, offset);
}

ssize_t pwrite64(int fd, const void* buffer, size_t count, off64_t offset) {
  static const auto real = next<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
  if (disk_is_full_for(fd)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buffer, count, offset);
}

}  // extern "C"
