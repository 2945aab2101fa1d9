#pragma once
// The single writer: one thread owns the only writing connection and runs write tasks one after
// the other, in submission order. Other threads read on their own connections (WAL lets readers
// proceed while the writer commits), so there is never contention for SQLite's write lock.
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>

#include "meniscus/storage/database.hpp"

namespace meniscus::storage {

class Writer {
 public:
  // Opens (and migrates) the database at `path` on the calling thread; then starts the thread.
  explicit Writer(const std::string& path, const OpenOptions& options = {});
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer();  // stop()

  // Queues `task(Database&)`; the future holds its result or its exception. Throws StorageError
  // once stop() has begun.
  template <class Task>
  auto submit(Task task) -> std::future<std::invoke_result_t<Task&, Database&>> {
    using Result = std::invoke_result_t<Task&, Database&>;
    auto packaged = std::make_shared<std::packaged_task<Result(Database&)>>(std::move(task));
    auto future = packaged->get_future();
    enqueue([packaged](Database& db) { (*packaged)(db); });
    return future;
  }

  // Runs `task` on the writer thread and waits for it; rethrows its exception.
  template <class Task>
  auto run(Task task) -> std::invoke_result_t<Task&, Database&> {
    return submit(std::move(task)).get();
  }

  // Runs every task already queued, then ends the thread. Idempotent.
  void stop();

 private:
  void enqueue(std::function<void(Database&)> task);
  void loop();

  Database db_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void(Database&)>> tasks_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace meniscus::storage
