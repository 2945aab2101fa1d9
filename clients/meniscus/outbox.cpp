#include "outbox.hpp"

#include <cstdlib>
#include <system_error>

#include "meniscus/common/error.hpp"
#include "meniscus/experiment/sha256.hpp"

namespace meniscus::cli {

Outbox::Outbox(std::filesystem::path path) : path_(std::move(path)) {
  if (std::ifstream in(path_, std::ios::binary); in) {
    resumed_ = true;
    for (;;) {
      unsigned char size_bytes[4];
      if (!in.read(reinterpret_cast<char*>(size_bytes), 4)) break;
      const std::uint32_t size = size_bytes[0] | (size_bytes[1] << 8) | (size_bytes[2] << 16) |
                                 (std::uint32_t(size_bytes[3]) << 24);
      std::string bytes(size, '\0');
      // A record cut short by a crash is the end of what was written.
      if (!in.read(bytes.data(), size)) break;
      v1::OutboxRecord record;
      if (!record.ParseFromString(bytes)) break;
      fold(record);
    }
  }
  if (!path_.parent_path().empty()) std::filesystem::create_directories(path_.parent_path());
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw InputError(path_.string(), "cannot write the acquisition outbox");
}

void Outbox::fold(v1::OutboxRecord& record) {
  if (!record.open_request_id().empty()) open_request_id_ = record.open_request_id();
  if (record.run_id() != 0) run_id_ = record.run_id();
  if (record.acked_seq() > acked_seq_) {
    acked_seq_ = record.acked_seq();
    pending_.erase(pending_.begin(), pending_.upper_bound(acked_seq_));
  }
  for (const auto& block : record.batch().blocks()) blocks_[block.index()] = block;
  for (auto& sample : *record.mutable_batch()->mutable_samples()) {
    highest_written_ = std::max(highest_written_, sample.seq());
    if (sample.seq() > acked_seq_) pending_[sample.seq()] = std::move(sample);
  }
}

void Outbox::append(v1::OutboxRecord record) {
  const std::string bytes = record.SerializeAsString();
  const auto size = static_cast<std::uint32_t>(bytes.size());
  const char size_bytes[4] = {static_cast<char>(size & 0xff), static_cast<char>((size >> 8) & 0xff),
                              static_cast<char>((size >> 16) & 0xff),
                              static_cast<char>((size >> 24) & 0xff)};
  out_.write(size_bytes, 4);
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  // Flushed to the OS before the samples go on the wire: a killed client loses nothing.
  out_.flush();
  if (!out_) throw std::runtime_error(path_.string() + ": cannot write the acquisition outbox");
  fold(record);
}

void Outbox::record_open(const std::string& request_id, const std::string& file) {
  v1::OutboxRecord record;
  record.set_open_request_id(request_id);
  record.set_file(file);
  append(std::move(record));
}

void Outbox::record_run(std::uint64_t run_id) {
  v1::OutboxRecord record;
  record.set_run_id(run_id);
  append(std::move(record));
}

void Outbox::record_batch(v1::AppendSamples batch) {
  v1::OutboxRecord record;
  *record.mutable_batch() = std::move(batch);
  append(std::move(record));
}

void Outbox::record_ack(std::uint64_t acked_seq) {
  if (acked_seq <= acked_seq_) return;
  v1::OutboxRecord record;
  record.set_acked_seq(acked_seq);
  append(std::move(record));
}

void Outbox::remove() {
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

std::filesystem::path Outbox::default_path(const std::string& export_path) {
  std::filesystem::path base;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0') {
    base = state;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    base = std::filesystem::path(home) / ".local" / "state";
  } else {
    base = std::filesystem::temp_directory_path();
  }
  const std::string absolute = std::filesystem::absolute(export_path).lexically_normal().string();
  return base / "meniscus" / "outbox" /
         (experiment::sha256_hex(absolute).substr(0, 32) + ".outbox");
}

}  // namespace meniscus::cli
