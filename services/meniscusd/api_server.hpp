#pragma once
// The ROUTER socket at --api, served by one thread: frames in, RequestHandler, frames out;
// acquisition requests first (request_queue.hpp).
#include <atomic>
#include <optional>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "meniscus/bus/curve_keys.hpp"
#include "request_handler.hpp"
#include "request_queue.hpp"

namespace meniscus::daemon {

class ApiServer {
 public:
  // Binds `endpoint` now, so that a taken address fails at start-up. With `curve` (the server's
  // key pair) every connection is authenticated by the context's ZapHandler.
  ApiServer(zmq::context_t& context, const std::string& endpoint, RequestHandler& handler,
            const std::optional<bus::CurveKeyPair>& curve = std::nullopt);
  ApiServer(const ApiServer&) = delete;
  ApiServer& operator=(const ApiServer&) = delete;
  ~ApiServer();  // stop()

  void start();
  // Stops accepting: the thread ends after the request in hand and the socket closes.
  void stop();

 private:
  void loop();
  void receive_available();
  void serve(ReceivedRequest received);

  zmq::socket_t socket_;
  RequestHandler& handler_;
  RequestQueue pending_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace meniscus::daemon
