#pragma once
// The daemon's recent events for the dashboard: every event EventPublisher sends, numbered in
// publication order, kept (the newest `capacity`) so that a browser that reconnects with
// Last-Event-ID gets what it missed. An event id is "<boot>-<seq>": `boot` tells a restarted
// daemon's numbers from the last one's.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

struct LoggedEvent {
  std::uint64_t seq = 0;
  std::string topic;
  // {"id": "<boot>-<seq>", "topic": "...", "event": <the Event in protobuf JSON>}
  std::string json;
};

// What follows a point of the log.
struct EventPage {
  std::vector<LoggedEvent> events;
  // Some events after the point are no longer kept (or the point is another boot's): whoever
  // asked must reload what it shows from the queries.
  bool gap = false;
  std::uint64_t newest_seq = 0;
};

class EventLog {
 public:
  static constexpr std::size_t kDefaultCapacity = 20000;
  explicit EventLog(std::size_t capacity = kDefaultCapacity);

  // Thread-safe; called by EventPublisher::publish.
  void append(const std::string& topic, const v1::Event& event);

  std::string id_of(std::uint64_t seq) const;
  // The seq of an id this log gave; nullopt for a malformed id or another boot's.
  std::optional<std::uint64_t> seq_of(std::string_view id) const;

  // Up to `max` events after `after_seq` whose topic starts with `topic_prefix`, oldest first.
  EventPage after(std::uint64_t after_seq, std::string_view topic_prefix = {},
                  std::size_t max = kDefaultCapacity) const;
  std::uint64_t newest_seq() const;
  // Blocks until an event after `after_seq` is kept, `timeout` passes or stop(); true for an event.
  bool wait_after(std::uint64_t after_seq, std::chrono::milliseconds timeout) const;
  // Wakes every waiter for good (the server is stopping).
  void stop();
  bool stopped() const;

 private:
  const std::size_t capacity_;
  const std::int64_t boot_;  // unix ms when the log was made
  mutable std::mutex mutex_;
  mutable std::condition_variable appended_;
  std::deque<LoggedEvent> events_;
  std::uint64_t newest_seq_ = 0;
  bool stopped_ = false;
};

}  // namespace meniscus::daemon
