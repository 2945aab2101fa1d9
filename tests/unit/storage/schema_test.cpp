// Schema creation and forward migrations by PRAGMA user_version.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "meniscus/storage/schema.hpp"
#include "meniscus/v1/bus.pb.h"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

bool table_exists(Database& db, const std::string& name) {
  Statement statement =
      db.prepare("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
  statement.bind(1, name);
  statement.step();
  return statement.column_int(0) == 1;
}

// The first column of the one row `sql` gives.
std::int64_t single_int(Database& db, const std::string& sql) {
  Statement statement = db.prepare(sql);
  statement.step();
  return statement.column_int(0);
}
std::string single_text(Database& db, const std::string& sql) {
  Statement statement = db.prepare(sql);
  statement.step();
  return statement.column_text(0);
}

TEST(Schema, EmptyFileIsMigratedToTheLatestVersion) {
  testing::TempDatabase temp;
  Database db = Database::open(temp.path());
  EXPECT_EQ(schema_version(db), 0);
  EXPECT_EQ(migrate(db), 0);
  EXPECT_EQ(schema_version(db), latest_schema_version());
  for (const char* table : {"materials", "liquids", "shear_cells", "experiment_runs", "raw_samples",
                            "derived_samples", "jobs", "job_tags", "simulation_results",
                            "simulation_samples", "steady_states", "comparisons"}) {
    EXPECT_TRUE(table_exists(db, table)) << table;
  }
}

std::vector<std::string> column_names(Database& db, const std::string& table) {
  Statement statement = db.prepare("SELECT name FROM pragma_table_info(?) ORDER BY cid");
  statement.bind(1, table);
  std::vector<std::string> names;
  while (statement.step()) names.push_back(statement.column_text(0));
  return names;
}

// The job store reads and writes simulation_samples by SeriesPoint's field names and order; the
// migrations keep the columns as they were created, so the message has to match them.
TEST(Schema, SimulationSamplesHoldsTheSeriesPointFieldsInTheirOrder) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  std::vector<std::string> expected = {"job_id"};
  const auto& point = *v1::SeriesPoint::descriptor();
  for (int i = 0; i < point.field_count(); ++i) expected.push_back(point.field(i)->name());
  EXPECT_EQ(column_names(db, "simulation_samples"), expected);
}

TEST(Schema, MigratingAnUpToDateFileChangesNothing) {
  testing::TempDatabase temp;
  {
    Database db = open_and_migrate(temp.path());
    db.prepare("INSERT INTO liquids (name, viscosity_pa_s) VALUES ('silicone oil', 0.05)").run();
  }
  Database db = Database::open(temp.path());
  EXPECT_EQ(migrate(db), latest_schema_version());
  EXPECT_EQ(single_int(db, "SELECT count(*) FROM liquids"), 1);
}

TEST(Schema, AFileFromANewerBuildIsRefused) {
  testing::TempDatabase temp;
  {
    Database db = open_and_migrate(temp.path());
    db.execute_script("PRAGMA user_version = " + std::to_string(latest_schema_version() + 1));
  }
  Database db = Database::open(temp.path());
  EXPECT_THROW(migrate(db), StorageError);
}

TEST(Schema, ConnectionsUseWalAndFullSync) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  EXPECT_EQ(single_text(db, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(single_int(db, "PRAGMA synchronous"), 2);  // FULL
  EXPECT_EQ(single_int(db, "PRAGMA foreign_keys"), 1);
}

TEST(Schema, RawSamplesIgnoreAResentSequenceNumber) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  db.prepare("INSERT INTO experiment_runs (run_id, started_unix_ms) VALUES (1, 0)").run();
  Statement insert = db.prepare(
      "INSERT OR IGNORE INTO raw_samples (run_id, seq, time_s, torque_nm, received_unix_ms) "
      "VALUES (1, ?, ?, ?, 0)");
  for (const int seq : {1, 2, 2, 3, 1}) {
    insert.reset();
    insert.bind_all(seq, 0.1 * seq, 0.001 * seq).run();
  }
  Statement count = db.prepare("SELECT count(*), sum(seq) FROM raw_samples WHERE run_id = 1");
  count.step();
  EXPECT_EQ(count.column_int(0), 3);
  EXPECT_EQ(count.column_int(1), 6);
}

TEST(Schema, AStateOutsideTheKnownOnesIsRejected) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  EXPECT_THROW(db.prepare("INSERT INTO jobs (request_id, client, status, scene_json, "
                          "submitted_unix_ms) VALUES ('r', 'c', 'paused', '{}', 0)")
                   .run(),
               StorageError);
}

}  // namespace
}  // namespace meniscus::storage
