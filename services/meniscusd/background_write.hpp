#pragma once
// A write nobody waits for (progress, periodic checkpoints): queued on the writer thread, its
// failure logged, never thrown into the job that asked for it.
#include <spdlog/spdlog.h>

#include <cstdint>
#include <utility>

#include "meniscus/storage/writer.hpp"

namespace meniscus::daemon {

template <class Task>
void write_in_background(storage::Writer& writer, std::uint64_t job_id, const char* what,
                         Task task) {
  try {
    writer.submit([job_id, what, task = std::move(task)](storage::Database& db) {
      try {
        task(db);
      } catch (const std::exception& e) {
        spdlog::error("job {}: storing the {} failed: {}", job_id, what, e.what());
      }
    });
  } catch (const storage::StorageError& e) {
    spdlog::warn("job {}: {} not stored: {}", job_id, what, e.what());
  }
}

}  // namespace meniscus::daemon
