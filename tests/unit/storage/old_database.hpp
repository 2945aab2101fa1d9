#pragma once
// A database file as an older build left it: the schema up to `version`, and one job (id 1,
// "old job", 250 grains, in `status`) inserted with the columns every version has.
#include <string>

#include "meniscus/storage/database.hpp"
#include "meniscus/storage/schema.hpp"

namespace meniscus::storage::testing {

inline void write_old_database(const std::string& path, int version, const std::string& status) {
  Database db = Database::open(path);
  migrate_to(db, version);
  db.prepare(
        "INSERT INTO jobs (request_id, client, name, status, scene_json, particles, "
        "submitted_unix_ms) VALUES ('old', 'c', 'old job', ?, '{}', 250, 1)")
      .bind_all(status)
      .run();
}

}  // namespace meniscus::storage::testing
