#pragma once
// One meniscusd per database: an exclusive lock on DB.lock, held for the daemon's life (the
// kernel drops it when the process ends, even by SIGKILL), so that a second daemon cannot run the
// same jobs or overwrite the first one's outcomes.
#include <string>

namespace meniscus::daemon {

class DatabaseLock {
 public:
  // Takes the lock and writes our pid and api endpoint into the file. Throws std::runtime_error
  // naming the other daemon's pid and endpoint when it holds the lock.
  DatabaseLock(const std::string& db_path, const std::string& api_endpoint);
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;
  ~DatabaseLock();

  static std::string lock_path(const std::string& db_path) { return db_path + ".lock"; }

 private:
  int fd_ = -1;
};

}  // namespace meniscus::daemon
