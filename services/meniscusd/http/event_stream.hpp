#pragma once
// One browser's Server-Sent Events stream (/events) over the EventLog: where it resumes, and the
// text to send next. Messages: each event as `id: <boot>-<seq>` and `data: <LoggedEvent json>`;
// `event: hello` first on a fresh stream (its id is where the stream starts: load the queries,
// then apply what follows); `event: reset` when the resume point is gone (another boot, or
// events no longer kept): reload from the queries. A comment every kKeepAlive keeps proxies and
// the browser from timing the stream out.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "event_log.hpp"

namespace meniscus::daemon {

class EventStream {
 public:
  static constexpr std::chrono::seconds kKeepAlive{15};
  static constexpr std::chrono::milliseconds kRetry{1000};  // the browser's reconnect delay

  // `last_event_id`: the browser's Last-Event-ID, when it reconnects.
  EventStream(const EventLog& log, const std::optional<std::string>& last_event_id);

  // The next text to send: what is waiting, else what comes within `wait`, else a keep-alive
  // comment when one is due, else "".
  std::string next_chunk(std::chrono::milliseconds wait);
  bool finished() const { return log_.stopped(); }

 private:
  std::string events_after_cursor();

  const EventLog& log_;
  std::uint64_t cursor_ = 0;  // the last seq sent
  std::string opening_;       // retry, then hello or reset; sent with the first chunk
  std::chrono::steady_clock::time_point last_sent_;
};

}  // namespace meniscus::daemon
