#include "event_stream.hpp"

#include <nlohmann/json.hpp>

namespace meniscus::daemon {
namespace {

std::string control_message(const char* name, const std::string& id, const std::string& reason) {
  const nlohmann::json data = {{"id", id}, {"reason", reason}};
  return std::string("id: ") + id + "\nevent: " + name + "\ndata: " + data.dump() + "\n\n";
}

}  // namespace

EventStream::EventStream(const EventLog& log, const std::optional<std::string>& last_event_id)
    : log_(log), last_sent_(std::chrono::steady_clock::now()) {
  opening_ = "retry: " + std::to_string(kRetry.count()) + "\n\n";
  const std::uint64_t newest = log_.newest_seq();
  if (!last_event_id) {
    cursor_ = newest;
    opening_ += control_message("hello", log_.id_of(newest), "a new stream");
    return;
  }
  const auto seq = log_.seq_of(*last_event_id);
  if (seq && !log_.after(*seq, {}, 0).gap) {
    cursor_ = *seq;  // a clean resume: the events after it follow
    return;
  }
  cursor_ = newest;
  opening_ +=
      control_message("reset", log_.id_of(newest),
                      seq ? "events after " + *last_event_id + " are no longer kept"
                          : "'" + *last_event_id + "' is not an event of this daemon (restarted?)");
}

std::string EventStream::events_after_cursor() {
  const EventPage page = log_.after(cursor_);
  std::string text;
  if (page.gap) {
    // The browser fell so far behind that the log dropped some: it reloads instead.
    cursor_ = page.newest_seq;
    return control_message("reset", log_.id_of(cursor_), "the stream fell behind");
  }
  for (const auto& event : page.events) {
    text += "id: " + log_.id_of(event.seq) + "\ndata: " + event.json + "\n\n";
    cursor_ = event.seq;
  }
  return text;
}

std::string EventStream::next_chunk(std::chrono::milliseconds wait) {
  std::string text = std::move(opening_);
  opening_.clear();
  if (log_.newest_seq() <= cursor_ && text.empty()) log_.wait_after(cursor_, wait);
  text += events_after_cursor();
  const auto now = std::chrono::steady_clock::now();
  if (text.empty() && now - last_sent_ >= kKeepAlive) text = ": keep-alive\n\n";
  if (!text.empty()) last_sent_ = now;
  return text;
}

}  // namespace meniscus::daemon
