#include "event_publisher.hpp"

#include <zmq_addon.hpp>

#include "meniscus/bus/framing.hpp"
#include "zap_handler.hpp"

namespace meniscus::daemon {

EventPublisher::EventPublisher(zmq::context_t& context, const std::string& endpoint,
                               const std::optional<bus::CurveKeyPair>& curve)
    : socket_(context, zmq::socket_type::pub) {
  socket_.set(zmq::sockopt::linger, 200);  // a last done event gets a moment to leave on stop
  if (curve) bus::set_server_curve(socket_, *curve, kZapDomain);
  socket_.bind(endpoint);
  thread_ = std::thread([this] { loop(); });
}

EventPublisher::~EventPublisher() {
  stop();
}

void EventPublisher::publish(std::string topic, v1::Event event) {
  if (tap_) tap_(topic, event);
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    if (pending_.size() >= kMaxPending) pending_.pop_front();
    pending_.emplace_back(std::move(topic), std::move(event));
  }
  wake_.notify_one();
}

void EventPublisher::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void EventPublisher::loop() {
  for (;;) {
    std::deque<std::pair<std::string, v1::Event>> batch;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
      if (pending_.empty()) break;  // stopping, all sent
      batch.swap(pending_);
    }
    for (const auto& [topic, event] : batch) {
      // PUB never blocks: above its high-water mark it drops, which is the documented contract.
      zmq::send_multipart(socket_, bus::encode_event(topic, event), zmq::send_flags::dontwait);
    }
  }
  socket_.close();
}

}  // namespace meniscus::daemon
