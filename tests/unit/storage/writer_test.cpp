// The single writer thread: order, results, exceptions, draining on stop.
#include "meniscus/storage/writer.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

TEST(Writer, MigratesTheFileItOpens) {
  testing::TempDatabase temp;
  Writer writer(temp.path());
  EXPECT_EQ(writer.run([](Database& db) { return schema_version(db); }), latest_schema_version());
}

TEST(Writer, TasksFromManyThreadsAllRunInOneThread) {
  testing::TempDatabase temp;
  Writer writer(temp.path());
  std::thread::id writer_thread = writer.run([](Database&) { return std::this_thread::get_id(); });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i) {
        const auto id = writer.run([&](Database& db) {
          db.prepare("INSERT INTO liquids (name) VALUES (?)")
              .bind(1, "liquid " + std::to_string(t) + "/" + std::to_string(i))
              .run();
          return std::this_thread::get_id();
        });
        EXPECT_EQ(id, writer_thread);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  Database reader = Database::open(temp.path());
  Statement count = reader.prepare("SELECT count(*) FROM liquids");
  count.step();
  EXPECT_EQ(count.column_int(0), 100);
}

TEST(Writer, ATaskExceptionReachesItsCallerAndTheWriterGoesOn) {
  testing::TempDatabase temp;
  Writer writer(temp.path());
  auto failing = writer.submit([](Database& db) { db.prepare("INSERT INTO nowhere VALUES (1)"); });
  EXPECT_THROW(failing.get(), StorageError);
  EXPECT_EQ(writer.run([](Database&) { return 7; }), 7);
}

TEST(Writer, StopRunsWhatWasQueuedThenRefusesMore) {
  testing::TempDatabase temp;
  Writer writer(temp.path());
  std::vector<std::future<void>> pending;
  for (int i = 0; i < 50; ++i) {
    pending.push_back(writer.submit([i](Database& db) {
      db.prepare("INSERT INTO liquids (name) VALUES (?)").bind(1, std::to_string(i)).run();
    }));
  }
  writer.stop();
  for (auto& future : pending) EXPECT_NO_THROW(future.get());
  EXPECT_THROW(writer.submit([](Database&) {}), StorageError);
  Database reader = Database::open(temp.path());
  Statement count = reader.prepare("SELECT count(*) FROM liquids");
  count.step();
  EXPECT_EQ(count.column_int(0), 50);
}

}  // namespace
}  // namespace meniscus::storage
