#pragma once
// Sends the outbox's unacknowledged samples in batches, up to --in-flight of them before their
// Ack, so that the daemon commits one batch while the client prepares the next. Each Ack is
// recorded in the outbox. After a timeout, an UNAVAILABLE or a gap in what the daemon holds
// (a batch lost with a daemon that died), it drops what is in flight and resends every
// unacknowledged sample: the storage ignores duplicates, so each sample is stored once.
#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "acquire_args.hpp"
#include "meniscus/bus/pipeline.hpp"
#include "meniscus/v1/bus.pb.h"
#include "outbox.hpp"

namespace meniscus::cli {

using Clock = std::chrono::steady_clock;
using Blocks = std::map<std::uint32_t, v1::RunBlock>;

class SampleSender {
 public:
  SampleSender(const AcquireArgs& args, Outbox& outbox);

  // One request at a time (OpenRun, FinishRun), retried through timeouts and restarts.
  v1::Reply call(const v1::Request& request);

  // Sends what the window has room for and takes the replies already there; waits for replies
  // only while a whole batch is left unsent (so the client stays at most a batch ahead).
  void push(const Blocks& blocks);

  // Sends and takes replies until `until` (a paced replay waiting for its next point).
  void pump(const Blocks& blocks, Clock::time_point until);

  // Returns once the daemon holds every sample of the outbox.
  void drain(const Blocks& blocks);

 private:
  Clock::duration retry_for() const;
  Clock::duration timeout() const;
  // Samples written to the outbox and not sent since the last (re)start; seqs are contiguous.
  std::uint64_t unsent() const { return outbox_.highest_written_seq() - sent_up_to(); }
  std::uint64_t sent_up_to() const { return std::max(sent_up_to_, outbox_.acked_seq()); }

  void send_ready(const Blocks& blocks);
  void take_ready_replies();
  // Waits for one reply until `until`; restarts when nothing came back for --timeout.
  void await_reply(Clock::time_point until);
  void take(const v1::Reply& reply);
  void restart(const std::string& why);

  const AcquireArgs& args_;
  Outbox& outbox_;
  bus::Pipeline pipeline_;
  std::map<std::string, std::uint64_t> batches_;  // in flight: request_id -> its last seq
  std::uint64_t sent_up_to_ = 0;
  Clock::time_point last_reply_{};
  Clock::time_point waiting_since_ = Clock::now();  // for the sample after the acked ones
  bool recovering_ = false;
};

}  // namespace meniscus::cli
