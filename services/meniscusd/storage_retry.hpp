#pragma once
// Writes that must not be lost when the database's disk is full (or failing for a while): a
// job's outcome is kept in memory and written again until it is stored, so that the daemon goes
// on by itself once there is room, without a restart. Only a stop gives up, and then the job is
// still `running` in the database and resumes at the next start.
#include <spdlog/spdlog.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "meniscus/storage/database.hpp"

namespace meniscus::daemon {

inline constexpr std::chrono::milliseconds kStorageRetryInterval{1000};

// SQLITE_FULL and SQLITE_IOERR: the disk may have room (or work) again later.
bool is_passing_storage_failure(const storage::StorageError& error);

// Runs `write` until it returns without a passing storage failure; any other failure is thrown.
// Returns false when `stopping()` became true first (nothing was stored).
template <class Write>
bool write_until_stored(const std::string& what, const std::function<bool()>& stopping,
                        Write write) {
  bool warned = false;
  for (;;) {
    try {
      write();
      if (warned) spdlog::info("{}: stored after all", what);
      return true;
    } catch (const storage::StorageError& e) {
      if (!is_passing_storage_failure(e)) throw;
      if (!warned) {
        spdlog::error("{}: {}; kept in memory, retrying every {} ms until there is room", what,
                      e.what(), kStorageRetryInterval.count());
        warned = true;
      }
    }
    for (auto waited = std::chrono::milliseconds(0); waited < kStorageRetryInterval;
         waited += std::chrono::milliseconds(50)) {
      if (stopping()) {
        spdlog::warn("{}: not stored before the stop; it resumes at the next start", what);
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
}

}  // namespace meniscus::daemon
