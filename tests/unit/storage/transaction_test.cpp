// The RAII transaction: committed work stays, anything else is rolled back.
#include <gtest/gtest.h>

#include <stdexcept>

#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

std::int64_t count_materials(Database& db) {
  Statement count = db.prepare("SELECT count(*) FROM materials");
  count.step();
  return count.column_int(0);
}

void insert_material(Database& db, const std::string& name) {
  db.prepare("INSERT INTO materials (name) VALUES (?)").bind(1, name).run();
}

TEST(Transaction, CommittedWorkIsKept) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  {
    Transaction transaction(db);
    insert_material(db, "polystyrene");
    transaction.commit();
  }
  EXPECT_EQ(count_materials(db), 1);
}

TEST(Transaction, WorkIsRolledBackUnlessCommitted) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  {
    Transaction transaction(db);
    insert_material(db, "polystyrene");
  }
  EXPECT_EQ(count_materials(db), 0);
}

TEST(Transaction, AnExceptionRollsBackEverythingDoneBeforeIt) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  EXPECT_THROW(
      {
        Transaction transaction(db);
        insert_material(db, "glass");
        insert_material(db, "glass");  // UNIQUE(name): throws
        transaction.commit();
      },
      StorageError);
  EXPECT_EQ(count_materials(db), 0);
  // The connection is usable afterwards.
  insert_material(db, "glass");
  EXPECT_EQ(count_materials(db), 1);
}

TEST(Transaction, ASecondConnectionSeesOnlyCommittedRows) {
  testing::TempDatabase temp;
  Database writer = open_and_migrate(temp.path());
  Database reader = Database::open(temp.path());
  Transaction transaction(writer);
  insert_material(writer, "polystyrene");
  EXPECT_EQ(count_materials(reader), 0);
  transaction.commit();
  EXPECT_EQ(count_materials(reader), 1);
}

TEST(Statement, BlobsKeepEveryByte) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  const std::string bytes("a\0b\xff\0", 5);
  Statement select = db.prepare("SELECT ?, typeof(?2)");
  select.bind(1, Blob{bytes}).bind(2, Blob{""});
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_blob(0), bytes);
  EXPECT_EQ(select.column_text(1), "blob");
}

TEST(Statement, AnUnsignedValueTooLargeForSqliteIsRefused) {
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  Statement select = db.prepare("SELECT ?");
  EXPECT_THROW(select.bind(1, std::uint64_t{1} << 63), StorageError);
}

}  // namespace
}  // namespace meniscus::storage
