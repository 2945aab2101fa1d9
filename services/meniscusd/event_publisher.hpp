#pragma once
// The PUB socket. A ZeroMQ socket belongs to one thread, and events come from every worker, so
// they are queued here and sent by the publisher's own thread. Events are a convenience (PUB
// drops under load); the database holds everything they say.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "meniscus/bus/curve_keys.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

class EventPublisher {
 public:
  // Binds `endpoint` now, so that a taken address fails at start-up. With `curve` (the server's
  // key pair) subscribers are authenticated by the context's ZapHandler, as on the api.
  EventPublisher(zmq::context_t& context, const std::string& endpoint,
                 const std::optional<bus::CurveKeyPair>& curve = std::nullopt);
  EventPublisher(const EventPublisher&) = delete;
  EventPublisher& operator=(const EventPublisher&) = delete;
  ~EventPublisher();  // stop()

  // What else sees every event (the dashboard's event log), on the publishing thread: unlike
  // PUB, it is not dropped under load. Set before the first publish.
  using Tap = std::function<void(const std::string& topic, const v1::Event& event)>;
  void set_tap(Tap tap) { tap_ = std::move(tap); }

  void publish(std::string topic, v1::Event event);
  // Sends what is queued, then closes the socket. Idempotent.
  void stop();

 private:
  void loop();

  // Events beyond this many waiting are dropped, oldest first, as PUB would.
  static constexpr std::size_t kMaxPending = 10000;

  zmq::socket_t socket_;
  Tap tap_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::string, v1::Event>> pending_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace meniscus::daemon
