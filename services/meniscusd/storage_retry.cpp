#include "storage_retry.hpp"

#include <sqlite3.h>

namespace meniscus::daemon {

bool is_passing_storage_failure(const storage::StorageError& error) {
  const int primary = error.sqlite_code() & 0xff;
  return primary == SQLITE_FULL || primary == SQLITE_IOERR;
}

}  // namespace meniscus::daemon
