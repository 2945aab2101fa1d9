#pragma once
// The schema of the Meniscus database and its forward migrations.
// The version is PRAGMA user_version: 0 = empty file, N = migrations 1..N applied.
#include "meniscus/storage/database.hpp"

namespace meniscus::storage {

// The version this build writes.
int latest_schema_version();

int schema_version(Database& db);

// Applies the migrations the file lacks, each in its own transaction, so an interrupted upgrade
// leaves the file at the last complete version. Throws StorageError when the file was written by
// a newer build (its version is above latest_schema_version()): never guess at a future schema.
// Returns the version the file had before.
int migrate(Database& db);
// The same up to `version` only (tests build a file as an older build left it).
int migrate_to(Database& db, int version);

// Opens `path` for writing and brings its schema up to date.
Database open_and_migrate(const std::string& path, const OpenOptions& options = {});

}  // namespace meniscus::storage
