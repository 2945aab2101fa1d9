#include "meniscus/storage/writer.hpp"

#include <sqlite3.h>

#include "meniscus/storage/schema.hpp"

namespace meniscus::storage {

Writer::Writer(const std::string& path, const OpenOptions& options)
    : db_(open_and_migrate(path, options)), thread_([this] { loop(); }) {}

Writer::~Writer() {
  stop();
}

void Writer::enqueue(std::function<void(Database&)> task) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) throw StorageError(SQLITE_MISUSE, "writer: stopped, write refused");
    tasks_.push_back(std::move(task));
  }
  wake_.notify_one();
}

void Writer::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void Writer::loop() {
  for (;;) {
    std::function<void(Database&)> task;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
      if (tasks_.empty()) return;  // stopping, and everything queued has run
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    task(db_);  // a packaged_task: its exception lands in the caller's future
  }
}

}  // namespace meniscus::storage
