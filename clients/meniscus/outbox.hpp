#pragma once
// The acquisition client's outbox: every sample handed to the bus is first appended here, and every
// Ack too, so that a client restarted after a crash resumes the same run and resends what the
// daemon has not acknowledged. Append-only; removed once the run is finished.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "meniscus/v1/bus.pb.h"

namespace meniscus::cli {

class Outbox {
 public:
  // Reads what a previous client left at `path` (nothing when the file does not exist).
  explicit Outbox(std::filesystem::path path);

  const std::string& open_request_id() const { return open_request_id_; }
  std::uint64_t run_id() const { return run_id_; }
  std::uint64_t acked_seq() const { return acked_seq_; }
  // Samples written but not acknowledged, by seq; and the blocks they belong to.
  const std::map<std::uint64_t, v1::RunSample>& unacknowledged() const { return pending_; }
  const std::map<std::uint32_t, v1::RunBlock>& blocks() const { return blocks_; }
  std::uint64_t highest_written_seq() const { return highest_written_; }
  bool resumed() const { return resumed_; }

  void record_open(const std::string& request_id, const std::string& file);
  void record_run(std::uint64_t run_id);
  void record_batch(v1::AppendSamples batch);
  void record_ack(std::uint64_t acked_seq);
  // The run is finished: the outbox has nothing left to keep.
  void remove();

  // The default place: $XDG_STATE_HOME (or ~/.local/state)/meniscus/outbox/, one file per export.
  static std::filesystem::path default_path(const std::string& export_path);

 private:
  void append(v1::OutboxRecord record);
  // Takes the record's samples (moved, not copied: a batch is thousands of them).
  void fold(v1::OutboxRecord& record);

  std::filesystem::path path_;
  std::ofstream out_;
  std::string open_request_id_;
  std::uint64_t run_id_ = 0;
  std::uint64_t acked_seq_ = 0;
  std::uint64_t highest_written_ = 0;
  bool resumed_ = false;
  std::map<std::uint64_t, v1::RunSample> pending_;
  std::map<std::uint32_t, v1::RunBlock> blocks_;
};

}  // namespace meniscus::cli
