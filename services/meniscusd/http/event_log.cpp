#include "event_log.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>

#include "meniscus/proto/json.hpp"

namespace meniscus::daemon {

EventLog::EventLog(std::size_t capacity)
    : capacity_(capacity),
      boot_(std::chrono::duration_cast<std::chrono::milliseconds>(
                std::chrono::system_clock::now().time_since_epoch())
                .count()) {}

void EventLog::append(const std::string& topic, const v1::Event& event) {
  // Printed once here, outside the lock, however many browsers read it.
  const std::string body = proto::to_json(event);
  std::lock_guard lock(mutex_);
  const std::uint64_t seq = ++newest_seq_;
  std::string json = "{\"id\":" + nlohmann::json(id_of(seq)).dump() +
                     ",\"topic\":" + nlohmann::json(topic).dump() + ",\"event\":" + body + "}";
  events_.push_back({seq, topic, std::move(json)});
  if (events_.size() > capacity_) events_.pop_front();
  appended_.notify_all();
}

std::string EventLog::id_of(std::uint64_t seq) const {
  return std::to_string(boot_) + "-" + std::to_string(seq);
}

std::optional<std::uint64_t> EventLog::seq_of(std::string_view id) const {
  const std::string prefix = std::to_string(boot_) + "-";
  if (id.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view digits = id.substr(prefix.size());
  std::uint64_t seq = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), seq);
  if (error != std::errc() || end != digits.data() + digits.size() || digits.empty())
    return std::nullopt;
  return seq;
}

EventPage EventLog::after(std::uint64_t after_seq, std::string_view topic_prefix,
                          std::size_t max) const {
  std::lock_guard lock(mutex_);
  EventPage page;
  page.newest_seq = newest_seq_;
  const std::uint64_t oldest = events_.empty() ? newest_seq_ + 1 : events_.front().seq;
  page.gap = after_seq + 1 < oldest || after_seq > newest_seq_;
  // Seqs are consecutive in the deque, so the first wanted one is found by subtraction.
  const std::uint64_t first = std::max(after_seq + 1, oldest);
  for (std::size_t k = first - oldest; k < events_.size() && page.events.size() < max; ++k) {
    const LoggedEvent& event = events_[k];
    if (event.topic.compare(0, topic_prefix.size(), topic_prefix) == 0)
      page.events.push_back(event);
  }
  return page;
}

std::uint64_t EventLog::newest_seq() const {
  std::lock_guard lock(mutex_);
  return newest_seq_;
}

bool EventLog::wait_after(std::uint64_t after_seq, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return appended_.wait_for(lock, timeout, [&] { return stopped_ || newest_seq_ > after_seq; }) &&
         !stopped_;
}

void EventLog::stop() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
  appended_.notify_all();
}

bool EventLog::stopped() const {
  std::lock_guard lock(mutex_);
  return stopped_;
}

}  // namespace meniscus::daemon
